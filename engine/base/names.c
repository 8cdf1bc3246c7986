/* names.c - see names.h */
#include "engine/base/names.h"

#include <stdio.h>

void ancf_names_append(char *buf, size_t size, size_t *used, const char *name) {
  if (!buf || size == 0 || *used >= size)
    return;
  int n = snprintf(buf + *used, size - *used, "%s%s", *used ? ", " : "", name);
  *used = n < 0 ? size : *used + (size_t)n;
}
