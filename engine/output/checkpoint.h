/* checkpoint.h - restart files of long dynamic runs.
 *
 * With `output.checkpoint_every: T` a dynamic solver writes, at the first
 * output time at or after every multiple of T (and when a run is
 * interrupted), DIR/checkpoint.bin through a temporary file and rename,
 * after moving the previous one to DIR/checkpoint.prev.bin (the backup).
 * A checkpoint holds what the outputs need to continue (byte lengths of
 * probes.csv and the PVD series at that time, the summary's counters and
 * extremes, the last state) and the solver's own state as an opaque block.
 * It records the model's identity (a hash of everything that defines the
 * run except solver.t_end and the output block) and sizes; `ancf run CASE
 * --restart DIR` refuses a checkpoint whose identity does not match, and
 * falls back to the backup if the last one is unreadable or damaged (its
 * checksum fails).
 */
#ifndef ANCF_CHECKPOINT_H
#define ANCF_CHECKPOINT_H

#include <stddef.h>
#include <stdint.h>

#include "engine/case/case.h"
#include "engine/solvers/solver.h"
#include "engine/base/status.h"

typedef struct ancf_checkpoint {
  uint64_t identity;           /* ancf_case_identity of the run            */
  int ncoord, ndof, nmultipliers;
  double t;                    /* simulated time of the checkpoint          */
  long next_output;            /* index of the next output row              */
  long probes_bytes;           /* length of probes.csv up to row t          */
  long pvd_bytes;              /* length of the PVD series (-1: no VTK)     */
  long steps_written;
  int vtk_files;
  long vtk_next_step;          /* VTUs of this step on are dropped by a
                                  restart (frames off the vtk_every grid:
                                  the last row of a run or of an
                                  interruption, which the continued run
                                  would not have)                          */
  double last_t;
  double extreme_min[6], extreme_max[6]; /* monitors over the written rows */
  double first[6];         /* monitors of the first row (stability check)   */
  long nonfinite_steps;    /* rows with a NaN or Inf so far                 */
  double nonfinite_t;
  ancf_run_stats stats;
  double *last_q;              /* [ncoord]                                   */
  size_t solver_bytes;
  unsigned char *solver_state; /* the solver's own block                    */
} ancf_checkpoint;

/* Hash of the model as a run sees it: sizes, reference and initial state,
 * DOF map, element data, loads, joints' sizes, damping, solver name and the
 * solver options other than t_end. */
uint64_t ancf_case_identity(const ancf_case *c);

/* Writes dir/checkpoint.bin (the previous one becomes checkpoint.prev.bin). */
int ancf_checkpoint_write(const char *dir, const ancf_checkpoint *c,
                          ancf_error *err);
/* Reads dir/checkpoint.bin, else dir/checkpoint.prev.bin, and checks it
 * against the case cs. used: which file was read (may be NULL). */
int ancf_checkpoint_read(const char *dir, const ancf_case *cs,
                         ancf_checkpoint *c, char *used, size_t used_size,
                         ancf_error *err);
void ancf_checkpoint_free(ancf_checkpoint *c);

#endif
