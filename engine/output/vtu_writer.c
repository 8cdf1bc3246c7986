/* vtu_writer.c - see vtu_writer.h. The layout of the appended,
 * compressed arrays is VTK's (VTK file formats, "XML File Formats":
 * header_type="UInt64", compressor="vtkZLibDataCompressor"). */
#include "engine/output/vtu_writer.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#define VTU_BLOCK 32768 /* uncompressed bytes per block, VTK's default */

static const char *const type_names[] = {"Float64", "Int64", "Int32",
                                         "UInt8"};
static const size_t type_sizes[] = {8, 8, 4, 1};

void vtu_init(vtu_writer *w, int binary) {
  memset(w, 0, sizeof *w);
  w->binary = binary;
  /* level 1: output rows are written inside the run; the fastest level
   * already gives most of the size reduction on smooth float fields */
  w->level = 1;
}

void vtu_add(vtu_writer *w, vtu_section section, vtu_type type,
             const char *name, int components, const void *values,
             size_t count) {
  if (w->failed)
    return;
  if (w->n == w->cap) {
    int cap = w->cap ? 2 * w->cap : 16;
    vtu_array *a = realloc(w->arrays, (size_t)cap * sizeof *a);
    if (!a) {
      w->failed = 1;
      return;
    }
    w->arrays = a;
    w->cap = cap;
  }
  vtu_array *a = &w->arrays[w->n];
  memset(a, 0, sizeof *a);
  a->section = section;
  a->type = type;
  snprintf(a->name, sizeof a->name, "%s", name);
  a->components = components;
  a->count = count;
  size_t bytes = count * type_sizes[type];
  a->bytes = malloc(bytes ? bytes : 1);
  if (!a->bytes) {
    w->failed = 1;
    return;
  }
  memcpy(a->bytes, values, bytes);
  w->n++;
}

void vtu_free(vtu_writer *w) {
  for (int i = 0; i < w->n; i++)
    free(w->arrays[i].bytes);
  free(w->arrays);
  memset(w, 0, sizeof *w);
}

/* ---- binary: the compressed blocks of one array ------------------------ */

typedef struct blob {
  unsigned char *p;
  size_t n;
} blob;

/* header (UInt64: nblocks, block size, last block size, compressed sizes)
 * followed by the compressed blocks */
static int compress_array(const vtu_array *a, int level, blob *out) {
  size_t raw = a->count * type_sizes[a->type];
  uint64_t nb = raw ? (raw + VTU_BLOCK - 1) / VTU_BLOCK : 0;
  size_t head = (size_t)(3 + nb) * sizeof(uint64_t);
  size_t cap = head + (size_t)nb * compressBound(VTU_BLOCK);
  unsigned char *p = malloc(cap ? cap : 1);
  if (!p)
    return ANCF_ERR_MEMORY;
  uint64_t *h = (uint64_t *)(void *)p;
  h[0] = nb;
  h[1] = VTU_BLOCK;
  h[2] = nb ? raw - (size_t)(nb - 1) * VTU_BLOCK : 0;
  size_t at = head;
  for (uint64_t b = 0; b < nb; b++) {
    size_t len = b + 1 < nb ? VTU_BLOCK : (size_t)h[2];
    uLongf got = (uLongf)(cap - at);
    if (compress2(p + at, &got, a->bytes + b * VTU_BLOCK, (uLong)len,
                  level) != Z_OK) {
      free(p);
      return ANCF_ERR_MEMORY;
    }
    h[3 + b] = got;
    at += got;
  }
  out->p = p;
  out->n = at;
  return ANCF_OK;
}

/* ---- ASCII: the values of one array ------------------------------------ */

static void print_values(FILE *f, const vtu_array *a) {
  size_t per_line = a->components > 1 ? (size_t)a->components : 6;
  for (size_t i = 0; i < a->count; i++) {
    switch (a->type) {
    case VTU_FLOAT64: {
      double v;
      memcpy(&v, a->bytes + 8 * i, 8);
      fprintf(f, "%.10g", v);
      break;
    }
    case VTU_INT64: {
      int64_t v;
      memcpy(&v, a->bytes + 8 * i, 8);
      fprintf(f, "%lld", (long long)v);
      break;
    }
    case VTU_INT32: {
      int32_t v;
      memcpy(&v, a->bytes + 4 * i, 4);
      fprintf(f, "%d", (int)v);
      break;
    }
    case VTU_UINT8:
      fprintf(f, "%u", (unsigned)a->bytes[i]);
      break;
    }
    fputc((i + 1) % per_line == 0 || i + 1 == a->count ? '\n' : ' ', f);
  }
}

/* The <DataArray> of array i: inline values (ASCII) or its offset in the
 * appended section. */
static void print_array(FILE *f, const vtu_writer *w, int i,
                        const uint64_t *offset) {
  const vtu_array *a = &w->arrays[i];
  fprintf(f, "<DataArray type=\"%s\" Name=\"%s\"", type_names[a->type],
          a->name);
  if (a->components > 1)
    fprintf(f, " NumberOfComponents=\"%d\"", a->components);
  if (a->section == VTU_FIELD_DATA)
    fprintf(f, " NumberOfTuples=\"%zu\"", a->count / (size_t)a->components);
  if (w->binary) {
    fprintf(f, " format=\"appended\" offset=\"%llu\"/>\n",
            (unsigned long long)offset[i]);
  } else {
    fprintf(f, " format=\"ascii\">\n");
    print_values(f, a);
    fprintf(f, "</DataArray>\n");
  }
}

static void print_section(FILE *f, const vtu_writer *w, vtu_section s,
                          const char *open, const char *close,
                          const uint64_t *offset) {
  int any = 0;
  for (int i = 0; i < w->n; i++)
    any |= w->arrays[i].section == s;
  if (!any)
    return;
  fputs(open, f);
  for (int i = 0; i < w->n; i++)
    if (w->arrays[i].section == s)
      print_array(f, w, i, offset);
  fputs(close, f);
}

static int host_is_little_endian(void) {
  const uint16_t one = 1;
  unsigned char b;
  memcpy(&b, &one, 1);
  return b == 1;
}

int vtu_write(vtu_writer *w, FILE *f, const char *path, long npoints,
              long ncells, ancf_error *err) {
  if (w->failed)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory writing %s", path);
  blob *blobs = calloc((size_t)w->n + 1, sizeof *blobs);
  uint64_t *offset = calloc((size_t)w->n + 1, sizeof *offset);
  int rc = blobs && offset ? ANCF_OK : ANCF_ERR_MEMORY;
  uint64_t at = 0;
  for (int i = 0; w->binary && rc == ANCF_OK && i < w->n; i++) {
    rc = compress_array(&w->arrays[i], w->level, &blobs[i]);
    offset[i] = at;
    at += blobs[i].n;
  }
  if (rc == ANCF_OK) {
    fprintf(f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" "
               "version=\"1.0\" byte_order=\"%s\" header_type=\"UInt64\"%s>\n"
               "<UnstructuredGrid>\n",
            host_is_little_endian() ? "LittleEndian" : "BigEndian",
            w->binary ? " compressor=\"vtkZLibDataCompressor\"" : "");
    print_section(f, w, VTU_FIELD_DATA, "<FieldData>\n", "</FieldData>\n",
                  offset);
    fprintf(f, "<Piece NumberOfPoints=\"%ld\" NumberOfCells=\"%ld\">\n",
            npoints, ncells);
    print_section(f, w, VTU_POINT_DATA, "<PointData>\n", "</PointData>\n",
                  offset);
    print_section(f, w, VTU_CELL_DATA, "<CellData>\n", "</CellData>\n",
                  offset);
    print_section(f, w, VTU_POINTS, "<Points>\n", "</Points>\n", offset);
    print_section(f, w, VTU_CELLS, "<Cells>\n", "</Cells>\n", offset);
    fputs("</Piece>\n</UnstructuredGrid>\n", f);
    if (w->binary) {
      /* the raw appended data start after the underscore */
      fputs("<AppendedData encoding=\"raw\">\n_", f);
      for (int i = 0; i < w->n; i++)
        fwrite(blobs[i].p, 1, blobs[i].n, f); /* errors: the caller's check */
      fputs("\n</AppendedData>\n", f);
    }
    fputs("</VTKFile>\n", f);
  }
  for (int i = 0; blobs && i < w->n; i++)
    free(blobs[i].p);
  free(blobs);
  free(offset);
  if (rc != ANCF_OK)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory writing %s", path);
  return ANCF_OK;
}
