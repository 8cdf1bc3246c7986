/* friction_registry.c - the friction laws compiled in, by their case-file
 * name (friction: {law: NAME}). A new law is one file in
 * engine/core/contact/ and one entry here (its declaration and its line in
 * the table; docs/architecture.md). */
#include <string.h>

#include "engine/base/names.h"
#include "engine/core/contact/contact.h"

extern const ancf_friction_type ancf_friction_coulomb;
extern const ancf_friction_type ancf_friction_bristle;

static const ancf_friction_type *const ancf_friction_types[] = {
    &ancf_friction_coulomb, &ancf_friction_bristle, NULL};

const ancf_friction_type *ancf_friction_type_find(const char *name) {
  for (int i = 0; ancf_friction_types[i]; i++)
    if (strcmp(ancf_friction_types[i]->name, name) == 0)
      return ancf_friction_types[i];
  return NULL;
}

void ancf_friction_type_list(char *buf, int size) {
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; ancf_friction_types[i]; i++)
    ancf_names_append(buf, (size_t)size, &used, ancf_friction_types[i]->name);
}
