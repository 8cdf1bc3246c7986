/* scene.c - gather/expand between element, full and free vectors, and the
 * small queries on a scene (see scene.h). */
#include "engine/core/scene.h"

#include "engine/core/contact/beam_contact.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *ancf_scene_unsymmetric_reason(const ancf_scene *s,
                                          int multipliers_in_matrix) {
  for (int l = 0; l < s->nloads; l++)
    if (s->loads[l].type->follower(&s->loads[l]))
      return "a follower load (an end or edge moment, a torque, a force "
             "following a body)";
  for (int f = 0; f < ancf_scene_nforce_all(s); f++)
    if (ancf_scene_force_at(s, f)->type->unsymmetric(ancf_scene_force_at(s, f)))
      return f < s->nforces
                 ? "a force element with damping or a follower direction"
                 : "contact with friction or damping"; /* couplings: never */
  if (multipliers_in_matrix && s->nmultipliers > 0)
    return "joint multipliers (a saddle-point matrix)";
  return NULL;
}

void ancf_scene_gather(const ancf_scene *s, int k, const double *q,
                       double *e) {
  int pos = 0;
  for (int a = s->element_node_start[k]; a < s->element_node_start[k + 1];
       a++) {
    int node = s->element_nodes[a];
    int off = s->node_offset[node], nc = s->node_ncoord[node];
    memcpy(e + pos, q + off, (size_t)nc * sizeof *e);
    pos += nc;
  }
}

void ancf_scene_expand(const ancf_scene *s, const double *u, double *q) {
  for (int i = 0; i < s->ncoord; i++) {
    int d = s->dof_of_coord[i];
    q[i] = d >= 0 ? u[d] : s->q_ref[i];
  }
}

void ancf_scene_restrict(const ancf_scene *s, const double *q, double *u) {
  for (int d = 0; d < s->ndof; d++)
    u[d] = q[s->coord_of_dof[d]];
}

int ancf_scene_element_counts(const ancf_scene *s, const char **names,
                              int *counts, int max) {
  int n = 0;
  for (int k = 0; k < s->nelements; k++) {
    const char *name = s->element_type[k]->name;
    int i;
    for (i = 0; i < n; i++)
      if (strcmp(names[i], name) == 0)
        break;
    if (i == n) {
      if (n == max)
        continue;
      names[n] = name;
      counts[n++] = 0;
    }
    counts[i]++;
  }
  return n;
}

int ancf_scene_body_of_element(const ancf_scene *s, int k) {
  int b = 0;
  while (b + 1 < s->nbodies && k >= s->bodies[b + 1].first_element)
    b++;
  return b;
}

/* Names of a node's coordinates, as in `fix` components. */
static const char *const scene_component[9] = {
    "x", "y", "z", "rx.x", "rx.y", "rx.z", "ry.x", "ry.y", "ry.z"};
static const char *const scene_rigid_component[12] = {
    "x", "y", "z", "a.x", "a.y", "a.z", "b.x", "b.y", "b.z", "c.x", "c.y", "c.z"};

void ancf_scene_describe_coordinate(const ancf_scene *s, int coord, char *buf,
                                    size_t size) {
  int node = s->coord_node[coord], k = coord - s->node_offset[node];
  int rigid =
      (s->bodies[s->node_body[node]].type->kind & ANCF_ELEMENT_RIGID) != 0;
  const char *name = k < 0                ? "a coordinate"
                     : rigid && k < 12    ? scene_rigid_component[k]
                     : !rigid && k < 9    ? scene_component[k]
                                          : "a coordinate";
  snprintf(buf, size, "%s of node %d of body '%s'", name, node,
           s->bodies[s->node_body[node]].name);
}

int ancf_scene_constraint_of_row(const ancf_scene *s, long row, int *local) {
  int c = 0;
  long r0 = 0;
  while (c + 1 < s->nconstraints && row >= r0 + s->constraints[c].nrows)
    r0 += s->constraints[c++].nrows;
  if (local)
    *local = (int)(row - r0);
  return c;
}

void ancf_scene_free(ancf_scene *s) {
  if (!s)
    return;
  free(s->node_ncoord);
  free(s->node_offset);
  free(s->node_body);
  free(s->q_ref);
  free(s->coord_node);
  free(s->dof_of_coord);
  free(s->coord_of_dof);
  free(s->element_type);
  free(s->element_node_start);
  free(s->element_nodes);
  free(s->element_data_offset);
  free(s->element_data);
  free(s->bodies);
  for (int i = 0; i < s->nloads; i++)
    ancf_ramp_free(&s->loads[i].ramp);
  free(s->loads);
  for (int f = 0; f < s->nforces; f++)
    if (s->forces[f].type && s->forces[f].type->free_data)
      s->forces[f].type->free_data(s->forces[f].data);
  free(s->forces);
  for (int f = 0; f < s->ncontact_elements; f++)
    if (s->contact_elements[f].type && s->contact_elements[f].type->free_data)
      s->contact_elements[f].type->free_data(s->contact_elements[f].data);
  free(s->contact_elements);
  for (int f = 0; f < s->ncouplings; f++)
    if (s->couplings[f].type && s->couplings[f].type->free_data)
      s->couplings[f].type->free_data(s->couplings[f].data);
  free(s->couplings);
  for (int p = 0; p < s->ncontacts; p++)
    ancf_beam_contact_free(s->contacts[p].beams);
  free(s->contacts);
  for (int c = 0; c < s->nconstraints; c++)
    ancf_constraint_free(&s->constraints[c]);
  free(s->constraints);
  free(s->v_init);
  free(s);
}

/* The unknown of saddle column col, for a singular-matrix message: a
 * coordinate of a node, or a row of a joint. */
void ancf_scene_describe_unknown(const ancf_scene *m, long col, char *buf,
                                 size_t size) {
  buf[0] = '\0';
  if (col < 0)
    return;
  if (col < m->ndof) {
    char what[200];
    ancf_scene_describe_coordinate(m, m->coord_of_dof[col], what, sizeof what);
    snprintf(buf, size, " (the column of %s)", what);
    return;
  }
  int local, c = ancf_scene_constraint_of_row(m, col - m->ndof, &local);
  if (c < m->nconstraints)
    snprintf(buf, size,
             " (the column of row %d of joint '%s' (%s): redundant with "
             "another joint or a fixed coordinate?)",
             local, m->constraints[c].name, m->constraints[c].type->name);
}
