/* load_registry.c - the load types compiled in, by their case-file name. A
 * new load type is one file in engine/core/loads/ and one entry here
 * (its declaration and its line in the table; docs/architecture.md). */
#include <string.h>

#include "engine/base/names.h"
#include "engine/core/load.h"

extern const ancf_load_type ancf_point_force_load;
extern const ancf_load_type ancf_end_moment_load;
extern const ancf_load_type ancf_gravity_load;
extern const ancf_load_type ancf_edge_force_load;
extern const ancf_load_type ancf_edge_moment_load;
extern const ancf_load_type ancf_torque_load;

static const ancf_load_type *const ancf_load_types[] = {
    &ancf_point_force_load, &ancf_end_moment_load, &ancf_gravity_load,
    &ancf_edge_force_load,  &ancf_edge_moment_load, &ancf_torque_load, NULL};

const ancf_load_type *ancf_load_type_find(const char *name) {
  for (int i = 0; ancf_load_types[i]; i++)
    if (strcmp(ancf_load_types[i]->name, name) == 0)
      return ancf_load_types[i];
  return NULL;
}

void ancf_load_type_list(char *buf, int size) {
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; ancf_load_types[i]; i++)
    ancf_names_append(buf, (size_t)size, &used, ancf_load_types[i]->name);
}
