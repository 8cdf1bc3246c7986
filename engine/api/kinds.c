/* kinds.c - ancf_kinds (include/ancf/ancf.h): the names a case may use,
 * from the registries (engine/case/case_kinds.c). */
#include <stdio.h>

#include "engine/case/case.h"
#include "include/ancf/ancf.h"

int ancf_kinds(const char *category, char *buf, int size) {
  ancf_error err = {0, ""};
  int rc = ancf_case_kinds(category, buf, size, &err);
  if (rc != ANCF_OK && buf && size > 0)
    snprintf(buf, (size_t)size, "%s", err.message);
  return rc;
}
