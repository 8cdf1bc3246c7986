/* output.h - what a run writes: probes.csv, summary.json, vtk/ (VTU + PVD).
 *
 * probes.csv gets one row per converged step, flushed at once, so a run that
 * stops keeps every step it converged. summary.json is written at the end,
 * also when the run failed. VTU files hold the deformed structure: beams as
 * poly-lines sampled inside each element.
 */
#ifndef ANCF_OUTPUT_H
#define ANCF_OUTPUT_H

#include <stdio.h>

#include "model.h"
#include "solver.h"
#include "status.h"

typedef struct ancf_output {
  const ancf_model *model;
  char directory[1024];
  FILE *probes;
  FILE *pvd;
  int vtk_files;
  long steps_written;
  double *last_q;          /* [ncoord] last written state                   */
  double last_t;
  int progress;            /* print a progress line on stderr               */
  double start_wall;
  double t_end;            /* for the time-left estimate                     */
} ancf_output;

int ancf_output_open(ancf_output *out, const ancf_model *m, const char *dir,
                     int progress, ancf_error *err);
/* One converged step: q is the full coordinate vector. */
int ancf_output_step(ancf_output *out, long step, double t, const double *q,
                     int newton_iterations, ancf_error *err);
/* Writes summary.json and closes the files. status is the run's status,
 * message its message (or "" on success). */
int ancf_output_close(ancf_output *out, const ancf_run_stats *stats,
                      int status, const char *message, ancf_error *err);

double ancf_wall_seconds(void);

#endif
