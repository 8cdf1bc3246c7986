/* options.c - typed, range-checked reading of a solver's options. */
#include "engine/base/options.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static ancf_option *ancf_options_find(ancf_options *o, const char *key) {
  for (int i = 0; i < o->n; i++)
    if (strcmp(o->items[i].key, key) == 0) {
      o->items[i].used = 1;
      return &o->items[i];
    }
  return NULL;
}

int ancf_options_get_double(ancf_options *o, const char *key, double def,
                            double lo, double hi, double *out,
                            ancf_error *err) {
  ancf_option *it = ancf_options_find(o, key);
  if (!it) {
    *out = def;
    return ANCF_OK;
  }
  if (!it->is_number)
    return ancf_fail(err, ANCF_ERR_INPUT, "%s: %s.%s must be a number, not '%s'",
                     it->where, o->block, key, it->value);
  if (!(it->number >= lo && it->number <= hi))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s: %s.%s = %g is out of range [%g, %g]", it->where,
                     o->block, key, it->number, lo, hi);
  *out = it->number;
  return ANCF_OK;
}

int ancf_options_get_int(ancf_options *o, const char *key, int def, int lo,
                         int hi, int *out, ancf_error *err) {
  ancf_option *it = ancf_options_find(o, key);
  if (!it) {
    *out = def;
    return ANCF_OK;
  }
  /* whole: no cast to an integer type before the range test (a huge value
   * would overflow it) */
  if (!it->is_number || !isfinite(it->number) ||
      it->number != floor(it->number))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s: %s.%s must be a whole number, not '%s'", it->where,
                     o->block, key, it->value);
  if (!(it->number >= lo && it->number <= hi))
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s: %s.%s = %g is out of range [%d, %d]", it->where,
                     o->block, key, it->number, lo, hi);
  *out = (int)it->number;
  return ANCF_OK;
}

int ancf_options_get_choice(ancf_options *o, const char *key, int def,
                            const char *const *choices, int *out,
                            ancf_error *err) {
  ancf_option *it = ancf_options_find(o, key);
  if (!it) {
    *out = def;
    return ANCF_OK;
  }
  char list[512] = "";
  for (int i = 0; choices[i]; i++) {
    if (strcmp(choices[i], it->value) == 0) {
      *out = i;
      return ANCF_OK;
    }
    strncat(list, i ? ", " : "", sizeof list - strlen(list) - 1);
    strncat(list, choices[i], sizeof list - strlen(list) - 1);
  }
  return ancf_fail(err, ANCF_ERR_INPUT, "%s: %s.%s = '%s' is not one of: %s",
                   it->where, o->block, key, it->value, list);
}

int ancf_options_get_bool(ancf_options *o, const char *key, int def, int *out,
                          ancf_error *err) {
  ancf_option *it = ancf_options_find(o, key);
  if (!it) {
    *out = def;
    return ANCF_OK;
  }
  static const char *const yes[] = {"true", "yes", "on", NULL};
  static const char *const no[] = {"false", "no", "off", NULL};
  for (int i = 0; yes[i]; i++)
    if (strcasecmp(it->value, yes[i]) == 0) {
      *out = 1;
      return ANCF_OK;
    }
  for (int i = 0; no[i]; i++)
    if (strcasecmp(it->value, no[i]) == 0) {
      *out = 0;
      return ANCF_OK;
    }
  return ancf_fail(err, ANCF_ERR_INPUT, "%s: %s.%s must be true or false, not '%s'",
                   it->where, o->block, key, it->value);
}

int ancf_options_check_unused(const ancf_options *o, const char *const *known,
                              ancf_error *err) {
  for (int i = 0; i < o->n; i++) {
    if (o->items[i].used)
      continue;
    char list[512] = "";
    for (int k = 0; known && known[k]; k++) {
      strncat(list, k ? ", " : "", sizeof list - strlen(list) - 1);
      strncat(list, known[k], sizeof list - strlen(list) - 1);
    }
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s: unknown key '%s' in %s (expected one of: %s)",
                     o->items[i].key_where, o->items[i].key, o->block, list);
  }
  return ANCF_OK;
}

void ancf_options_free(ancf_options *o) {
  free(o->items);
  o->items = NULL;
  o->n = 0;
}
