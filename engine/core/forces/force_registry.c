/* force_registry.c - the force-element kinds compiled in, by their
 * case-file name, and the helpers their build ops share. A new kind is
 * one file in engine/core/forces/ and one entry here (its declaration and
 * its line in the table; docs/architecture.md). */
#include <string.h>

#include "engine/base/names.h"
#include "engine/core/force_element.h"
#include "engine/core/scene.h"

extern const ancf_force_type ancf_spring_damper_force;
extern const ancf_force_type ancf_rotational_spring_damper_force;
extern const ancf_force_type ancf_torque_motor_force;
extern const ancf_force_type ancf_bushing_force;

static const ancf_force_type *const ancf_force_types[] = {
    &ancf_spring_damper_force, &ancf_rotational_spring_damper_force,
    &ancf_torque_motor_force, &ancf_bushing_force, NULL};

const ancf_force_type *ancf_force_type_find(const char *name) {
  for (int i = 0; ancf_force_types[i]; i++)
    if (strcmp(ancf_force_types[i]->name, name) == 0)
      return ancf_force_types[i];
  return NULL;
}

void ancf_force_type_list(char *buf, int size) {
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; ancf_force_types[i]; i++)
    ancf_names_append(buf, (size_t)size, &used, ancf_force_types[i]->name);
}

int ancf_force_add_node(ancf_force_element *fe, const ancf_scene *s, int node) {
  int off = 0;
  for (int i = 0; i < fe->nnodes; i++) {
    if (fe->node[i] == node)
      return off;
    off += s->node_ncoord[fe->node[i]];
  }
  if (fe->nnodes == ANCF_FORCE_MAX_NODES)
    return -1;
  fe->node[fe->nnodes++] = node;
  fe->ncoord = off + s->node_ncoord[node];
  return off;
}

/* The x offset of q coordinate `coord` (its node added to fe), or -1. */
static int local_coord(ancf_force_element *fe, const ancf_scene *s, int coord) {
  int node = s->coord_node[coord];
  int off = ancf_force_add_node(fe, s, node);
  return off < 0 ? -1 : off + coord - s->node_offset[node];
}

int ancf_force_add_point(ancf_force_element *fe, const ancf_scene *s,
                         const ancf_point_ref *point, ancf_point_ref *local,
                         ancf_error *err) {
  *local = *point;
  for (int j = 0; j < point->nblocks; j++) {
    local->block[j] = local_coord(fe, s, point->block[j]);
    if (local->block[j] < 0)
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "a force element acts on at most %d nodes",
                       ANCF_FORCE_MAX_NODES);
  }
  if (point->nframe > 0) {
    local->frame = local_coord(fe, s, point->frame);
    if (local->frame < 0)
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "a force element acts on at most %d nodes",
                       ANCF_FORCE_MAX_NODES);
  }
  return ANCF_OK;
}
