/* fuzz_compare.c - libFuzzer target for `ancf compare`'s CSV reading and
 * comparison: any reference table, and any probes.csv, must give a
 * result or a refusal with a message, never a crash, leak or hang.
 *
 * Input: byte 0 is a mode, the rest a CSV file. Mode bit 0 set: the file
 * is the reference table, compared with a fixed probes.csv; clear: the
 * file is probes.csv, compared with a fixed reference table. The fixed
 * files are FUZZ_PROBES and FUZZ_REFERENCE in the environment
 * (tests/fuzz/run.sh: the cantilever_tip_load run and its closed-form
 * table). Files go to a private directory under $TMPDIR (or /tmp). */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "engine/api/ancf.h"
#include "engine/cli/cli.h"

typedef struct fuzz_state {
  const char *probes, *reference;
  char dir[512], file[600];
  FILE *report;
} fuzz_state;

static fuzz_state *fuzz_setup(void) {
  static fuzz_state S; /* the fuzzer's own process-wide fixture */
  if (S.report)
    return &S;
  S.probes = getenv("FUZZ_PROBES");
  S.reference = getenv("FUZZ_REFERENCE");
  if (!S.probes || !S.reference) {
    fprintf(stderr, "fuzz_compare: set FUZZ_PROBES and FUZZ_REFERENCE\n");
    abort();
  }
  const char *tmp = getenv("TMPDIR");
  snprintf(S.dir, sizeof S.dir, "%s/ancf-fuzz-csv-XXXXXX", tmp ? tmp : "/tmp");
  if (!mkdtemp(S.dir))
    abort();
  snprintf(S.file, sizeof S.file, "%s/table.csv", S.dir);
  S.report = fopen("/dev/null", "w");
  if (!S.report)
    abort();
  return &S;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  fuzz_state *S = fuzz_setup();
  if (size < 1)
    return 0;
  FILE *f = fopen(S->file, "wb");
  if (!f)
    abort();
  size_t w = fwrite(data + 1, 1, size - 1, f);
  if (fclose(f) != 0 || w != size - 1)
    abort();
  int as_reference = data[0] & 1;
  double worst;
  ancf_error err;
  err.message[0] = '\0';
  int rc = ancf_compare_worst(as_reference ? S->probes : S->file,
                              as_reference ? S->file : S->reference,
                              S->report, &worst, &err);
  if (rc != ANCF_OK && err.message[0] == '\0')
    __builtin_trap();
  return 0;
}
