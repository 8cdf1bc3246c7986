/* csv.h - the small numeric CSV reader of compare.c and bench.c: one
 * header line of column names, numeric rows, '#' comment lines. */
#ifndef ANCF_CSV_H
#define ANCF_CSV_H

#include "engine/base/status.h"

#define CMP_MAX_COLS 256

typedef struct csv_table {
  int ncols, nrows, caprows;
  char *names[CMP_MAX_COLS];
  double *data;  /* nrows * ncols, row-major */
  int header_line; /* the file's line of the header (1-based) */
  int *row_line;   /* the file's line of each data row */
} csv_table;

/* '#' lines go to meta[maxmeta][512] (if meta is not NULL). A UTF-8 byte
 * order mark at the start of the file is skipped. */
int csv_read(const char *path, csv_table *t, char meta[][512], int *nmeta,
             int maxmeta, ancf_error *err);
/* The same, with the file's line of each '#' line in meta_line[maxmeta]
 * (if not NULL). */
int csv_read_lines(const char *path, csv_table *t, char meta[][512],
                   int *meta_line, int *nmeta, int maxmeta, ancf_error *err);
void csv_free(csv_table *t);
/* Column index by name, or -1. */
int csv_column(const csv_table *t, const char *name);

#endif
