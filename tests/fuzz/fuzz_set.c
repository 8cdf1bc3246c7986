/* fuzz_set.c - libFuzzer target for `--set` overrides: any override text
 * applied to a valid case must give either a case or ANCF_ERR_INPUT /
 * ANCF_ERR_MEMORY with a message, never a crash, leak or hang.
 *
 * Input: byte 0 picks the case (below), the rest is up to 8 overrides
 * separated by newlines ("a.b=value", as `ancf run --set`). A last
 * override, limits.max_memory=256 MiB, bounds the models a mutant may ask
 * for (the set-up estimate refuses bigger ones before allocating), so
 * that a mutated element count cannot make one input take minutes.
 * Built and run by tests/fuzz/run.sh from the repository's root. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "engine/api/ancf.h"

#define MAX_SETS 8

static const char *const fuzz_cases[] = {
    "tests/bad_input/valid_base.yaml",            /* static beam, parameters */
    "cases/benchmarks/flexible_pendulum.yaml",    /* dynamics, a joint        */
    "tests/cases/beam_welded_to_hub.yaml"         /* a rigid body, a weld     */
};
/* (shell cases are left to fuzz_case_loader: building a shell model per
 * input made this target three times slower, and the overrides' parsing
 * does not depend on the element type) */

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size < 1 || size > 4096)
    return 0;
  const char *path = fuzz_cases[data[0] % (sizeof fuzz_cases /
                                           sizeof fuzz_cases[0])];
  char *text = malloc(size);
  if (!text)
    return 0;
  memcpy(text, data + 1, size - 1);
  text[size - 1] = '\0';
  const char *sets[MAX_SETS + 1];
  int nsets = 0;
  for (char *s = text; nsets < MAX_SETS;) {
    char *nl = strchr(s, '\n');
    if (nl)
      *nl = '\0';
    sets[nsets++] = s;
    if (!nl)
      break;
    s = nl + 1;
  }
  sets[nsets++] = "limits.max_memory=256 MiB";
  ancf_error err;
  err.message[0] = '\0';
  ancf_case *c = NULL;
  int rc = ancf_case_load(path, sets, nsets, &c, &err);
  free(text);
  if (rc == ANCF_OK)
    ancf_case_free(c);
  else if (err.message[0] == '\0')
    __builtin_trap(); /* every failure must say what is wrong */
  return 0;
}
