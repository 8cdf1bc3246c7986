/* fuzz_checkpoint.c - libFuzzer target for the checkpoint reader (`ancf run
 * --restart`): any file must be read or refused with a message, never a
 * crash, leak, hang or an implausible state accepted.
 *
 * Input: byte 0 is a mode, the rest the checkpoint file. Mode bit 0 writes
 * the case's own identity into the file, bit 1 recomputes its checksum
 * after the mutation (FNV-1a 64 over the body, as checkpoint.c), so that
 * mutants get past the identity and checksum tests and reach the fields;
 * bit 2 also writes the same bytes as the backup checkpoint.prev.bin.
 * The case: cases/benchmarks/flexible_pendulum.yaml (the seeds are its
 * checkpoints from generalized-alpha and IDA runs, tests/fuzz/run.sh).
 * Files go to a private directory under $TMPDIR (or /tmp). */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "engine/api/ancf.h"
#include "engine/output/checkpoint.h"

typedef struct fuzz_state {
  ancf_case *cs;
  uint64_t identity;
  char dir[512], file[600], backup[600];
} fuzz_state;

static fuzz_state *fuzz_setup(void) {
  static fuzz_state S; /* the fuzzer's own process-wide fixture */
  if (S.cs)
    return &S;
  ancf_error err;
  if (ancf_case_load("cases/benchmarks/flexible_pendulum.yaml", NULL, 0,
                     &S.cs, &err) != ANCF_OK) {
    fprintf(stderr, "fuzz_checkpoint: %s\n", err.message);
    abort();
  }
  S.identity = ancf_case_identity(S.cs);
  const char *tmp = getenv("TMPDIR");
  snprintf(S.dir, sizeof S.dir, "%s/ancf-fuzz-ckpt-XXXXXX", tmp ? tmp : "/tmp");
  if (!mkdtemp(S.dir))
    abort();
  snprintf(S.file, sizeof S.file, "%s/checkpoint.bin", S.dir);
  snprintf(S.backup, sizeof S.backup, "%s/checkpoint.prev.bin", S.dir);
  return &S;
}

static uint64_t fnv1a(const unsigned char *p, size_t n) {
  uint64_t h = 14695981039346656037ULL;
  for (size_t i = 0; i < n; i++)
    h = (h ^ p[i]) * 1099511628211ULL;
  return h;
}

static int write_file(const char *path, const unsigned char *p, size_t n) {
  FILE *f = fopen(path, "wb");
  if (!f)
    return -1;
  size_t w = fwrite(p, 1, n, f);
  return fclose(f) == 0 && w == n ? 0 : -1;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  fuzz_state *S = fuzz_setup();
  if (size < 1)
    return 0;
  int mode = data[0];
  size_t n = size - 1;
  unsigned char *p = malloc(n ? n : 1);
  if (!p)
    return 0;
  memcpy(p, data + 1, n);
  if ((mode & 1) && n >= 16)
    memcpy(p + 8, &S->identity, sizeof S->identity);
  if ((mode & 2) && n >= 24) {
    uint64_t sum = fnv1a(p + 8, n - 16);
    memcpy(p + n - 8, &sum, sizeof sum);
  }
  unlink(S->backup);
  if (write_file(S->file, p, n) != 0 ||
      ((mode & 4) && write_file(S->backup, p, n) != 0))
    abort();
  free(p);
  ancf_checkpoint c;
  ancf_error err;
  err.message[0] = '\0';
  if (ancf_checkpoint_read(S->dir, S->cs, &c, NULL, 0, &err) == ANCF_OK)
    ancf_checkpoint_free(&c);
  else if (err.message[0] == '\0')
    __builtin_trap();
  return 0;
}
