/* vtu_writer.h - one VTK XML UnstructuredGrid file (.vtu) from arrays.
 *
 * The caller adds the points, the cells (connectivity, offsets, types),
 * point data and cell data as arrays, then writes the file: either ASCII
 * (readable, large) or binary: every array in the appended section, raw
 * and zlib-compressed in 32 KiB blocks (VTK's vtkZLibDataCompressor
 * layout with UInt64 headers: block count, block size, last block size,
 * the compressed sizes, then the blocks), which ParaView, VTK's readers
 * and meshio read. Arrays are copied when added, so the caller's buffers
 * may be reused; the writer allocates, the caller frees it with
 * vtu_free whatever happened.
 */
#ifndef ANCF_VTU_WRITER_H
#define ANCF_VTU_WRITER_H

#include <stddef.h>
#include <stdio.h>

#include "engine/base/status.h"

typedef enum vtu_section {
  VTU_POINTS,     /* the one Points array (Float64, 3 components)     */
  VTU_CELLS,      /* connectivity, offsets (Int64), types (UInt8)     */
  VTU_POINT_DATA,
  VTU_CELL_DATA,
  VTU_FIELD_DATA  /* one tuple per array (e.g. TimeValue)             */
} vtu_section;

typedef enum vtu_type { VTU_FLOAT64, VTU_INT64, VTU_INT32, VTU_UINT8 } vtu_type;

typedef struct vtu_array {
  vtu_section section;
  vtu_type type;
  char name[64];
  int components;
  size_t count;          /* values (tuples x components)                */
  unsigned char *bytes;  /* the raw values                               */
} vtu_array;

typedef struct vtu_writer {
  int binary;            /* 1: appended raw, zlib; 0: ASCII               */
  int level;             /* zlib compression level                        */
  vtu_array *arrays;
  int n, cap;
  int failed;            /* out of memory while adding                    */
} vtu_writer;

void vtu_init(vtu_writer *w, int binary);
/* Adds a copy of values[count] (count = tuples x components). */
void vtu_add(vtu_writer *w, vtu_section section, vtu_type type,
             const char *name, int components, const void *values,
             size_t count);
/* Writes the file to f (npoints, ncells: the piece's sizes); the caller
 * checks and closes f (path for messages). */
int vtu_write(vtu_writer *w, FILE *f, const char *path, long npoints,
              long ncells, ancf_error *err);
void vtu_free(vtu_writer *w);

#endif
