/* constraint_registry.c - the constraint kinds compiled in, by their
 * case-file name. A new kind is one file in constraints/ and one entry here
 * (its declaration and its line in the table; docs/architecture.md). */
#include <string.h>

#include "engine/base/names.h"
#include "constraints/constraint.h"

extern const ancf_constraint_type ancf_spherical_joint;
extern const ancf_constraint_type ancf_hinge_joint;
extern const ancf_constraint_type ancf_prescribed_motion;
extern const ancf_constraint_type ancf_distance_joint;
extern const ancf_constraint_type ancf_rigid_frame;
extern const ancf_constraint_type ancf_revolute_joint;
extern const ancf_constraint_type ancf_prismatic_joint;
extern const ancf_constraint_type ancf_weld_joint;
extern const ancf_constraint_type ancf_rotation_motor;

static const ancf_constraint_type *const ancf_constraint_types[] = {
    &ancf_spherical_joint, &ancf_hinge_joint, &ancf_prescribed_motion,
    &ancf_distance_joint, &ancf_revolute_joint, &ancf_prismatic_joint,
    &ancf_weld_joint, &ancf_rotation_motor, &ancf_rigid_frame, NULL};

const ancf_constraint_type *ancf_constraint_type_find(const char *name) {
  for (int i = 0; ancf_constraint_types[i]; i++)
    if (strcmp(ancf_constraint_types[i]->name, name) == 0)
      return ancf_constraint_types[i];
  return NULL;
}

void ancf_constraint_type_list(char *buf, int size) {
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; ancf_constraint_types[i]; i++)
    ancf_names_append(buf, (size_t)size, &used, ancf_constraint_types[i]->name);
}

void ancf_constraint_free(ancf_constraint *c) {
  if (c->type && c->type->free_data)
    c->type->free_data(c->data);
  c->data = NULL;
}
