/* case_joints.c - the joints: block (docs/case-format.md): each joint's
 * `type` names a constraint kind of the registry (constraints/constraint.h);
 * the kind's parameter table says which keys it reads and what they hold,
 * this file resolves them (node selectors, shell edges, components,
 * numbers, time functions) and hands them to the kind's build op. A new
 * kind needs nothing here. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/core/constraint_set.h"
#include "engine/case/case_loader.h"

/* Every row must hold a free coordinate, or the saddle matrix is singular
 * (a joint on coordinates a boundary condition fixes). */
static int joint_check_rows(loader *L, const ancf_constraint *c,
                            const cnode *j) {
  const ancf_scene *m = L->m;
  int nnz = c->type->jacobian_nnz(c);
  int *rows = malloc(((size_t)nnz + 1) * sizeof(int));
  int *coords = malloc(((size_t)nnz + 1) * sizeof(int));
  char *free_row = calloc((size_t)c->nrows + 1, 1);
  int rc = rows && coords && free_row
               ? ANCF_OK
               : ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  if (rc == ANCF_OK) {
    c->type->jacobian_pattern(c, rows, coords);
    for (int e = 0; e < nnz; e++)
      if (m->dof_of_coord[coords[e]] >= 0)
        free_row[rows[e]] = 1;
    for (int r = 0; r < c->nrows && rc == ANCF_OK; r++)
      if (!free_row[r])
        rc = ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: joint '%s' (row %d) acts only on coordinates "
                       "that a boundary condition already fixes: remove one "
                       "of the two",
                       case_where(L, j), c->name, r);
  }
  free(rows);
  free(coords);
  free(free_row);
  return rc;
}

static int joint_push(loader *L, int *cap, const ancf_constraint *c) {
  ancf_scene *m = L->m;
  if (case_grow((void **)&m->constraints, sizeof *c, cap,
                m->nconstraints + 1))
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  m->constraints[m->nconstraints++] = *c;
  m->nmultipliers += c->nrows;
  return ANCF_OK;
}

/* Reads the parameters of kind T from j and builds the joint into c. */
static int joint_build(loader *L, cnode *j, const ancf_constraint_type *T,
                       ancf_constraint *c) {
  char what[96];
  snprintf(what, sizeof what, "a %s joint", T->name);
  case_params P;
  int rc = case_read_params(L, j, what, "type, name", T->params, &P);
  if (rc == ANCF_OK) {
    ancf_constraint_args args = {P.v, 1e-8 * fmax(L->m->size, 1e-300)};
    ancf_error why;
    int bad = -1;
    c->type = T;
    if (T->build(c, &args, &bad, &why) != ANCF_OK) {
      rc = case_param_error(L, &P, j, bad, &why);
      ancf_constraint_free(c);
    }
  }
  case_params_free(&P);
  return rc;
}

static int load_joint(loader *L, cnode *j, int index, int *cap) {
  cnode *type, *v;
  ANCF_CALL(case_expect_kind(L, j, CN_MAP, "a joint"));
  ANCF_CALL(case_need(L, j, "type", "a joint", &type));
  ANCF_CALL(case_expect_kind(L, type, CN_SCALAR, "joint type"));
  ancf_constraint c;
  memset(&c, 0, sizeof c);
  snprintf(c.name, sizeof c.name, "joint %d", index);
  if ((v = cn_get(j, "name")))
    ANCF_CALL(case_read_name(L, v, "joint name", c.name));
  for (int k = 0; k < L->m->nconstraints; k++)
    if (v && strcmp(L->m->constraints[k].name, c.name) == 0)
      return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: a second joint named '%s'",
                       case_where(L, v), c.name);
  const ancf_constraint_type *T = ancf_constraint_type_find(type->scalar);
  if (!T) {
    char known[256];
    ancf_constraint_type_list(known, sizeof known);
    return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: unknown joint type '%s' (%s)",
                     case_where(L, type), type->scalar, known);
  }
  char what[160];
  snprintf(what, sizeof what, "joint '%s' (%s) is", c.name, T->name);
  ANCF_CALL(case_require_solver(L, type, ANCF_SOLVER_HANDLES_JOINTS, what,
                                "or a boundary condition where the joint "
                                "holds coordinates fixed"));
  ANCF_CALL(joint_build(L, j, T, &c));
  int rc = joint_check_rows(L, &c, j);
  if (rc == ANCF_OK)
    rc = joint_push(L, cap, &c);
  if (rc != ANCF_OK)
    ancf_constraint_free(&c);
  return rc;
}

/* Tests the loader's own rows [0, r0 of `first`), the rows of the joints
 * in [s, k) not dropped, and rows [r0 of k, row] of joint k. */
static int probe_joints(const ancf_scene *m, ancf_rank_probe *p,
                        unsigned char *use, int first, int s, int k,
                        const unsigned char *drop, long row, int *dep,
                        ancf_error *err) {
  long r = 0;
  for (int c = 0; c < m->nconstraints; c++)
    for (int i = 0; i < m->constraints[c].nrows; i++, r++)
      use[r] = c < first || (c >= s && c < k && !drop[c]) ||
               (c == k && r <= row);
  return ancf_rank_probe_dependent(p, use, dep, err);
}

/* The joints that joint k's dependent row repeats: the latest joint *s
 * before k whose rows (with the loader's own and the joints after it)
 * already make the row dependent (a bisection; *s = k: only the bodies'
 * frame rows and k's own), then, for up to 8 joints between the two, those
 * not needed (drop[c] = 1). */
static int repeated_joints(const ancf_scene *m, ancf_rank_probe *p,
                           unsigned char *use, unsigned char *drop, int first,
                           int k, long row, int *s, ancf_error *err) {
  int lo = first, hi = k + 1, dep = 0;
  while (hi - lo > 1) {
    int mid = lo + (hi - lo) / 2;
    ANCF_CALL(probe_joints(m, p, use, first, mid, k, drop, row, &dep, err));
    if (dep)
      lo = mid;
    else
      hi = mid;
  }
  *s = lo;
  for (int c = lo + 1; c < k && k - lo <= 9; c++) {
    drop[c] = 1;
    ANCF_CALL(probe_joints(m, p, use, first, lo, k, drop, row, &dep, err));
    drop[c] = (unsigned char)dep;
  }
  return ANCF_OK;
}

/* "joint 'a' (revolute)", "joints 'a' and 'b'", "joints 'a', 'b' and 'c'"
 * or "joint 'a' and some of the N joints after it" into buf. */
static void name_joints(const ancf_scene *m, const unsigned char *drop,
                        int s, int k, char *buf, size_t size) {
  int nkept = 0, nmid = k - s - 1;
  for (int c = s; c < k; c++)
    nkept += !drop[c];
  if (nmid > 8) {
    snprintf(buf, size, "joint '%s' (%s) and some of the %d joints after it",
             m->constraints[s].name, m->constraints[s].type->name, nmid);
    return;
  }
  size_t len = (size_t)snprintf(buf, size, "joint%s", nkept > 1 ? "s" : "");
  for (int c = s, i = 0; c < k && len < size; c++) {
    if (drop[c])
      continue;
    i++;
    const char *sep = i == 1 ? " " : i == nkept ? " and " : ", ";
    len += (size_t)snprintf(buf + len, size - len, "%s'%s' (%s)", sep,
                            m->constraints[c].name,
                            m->constraints[c].type->name);
  }
}

/* What joint k's dependent row `row` repeats, for the message. */
static int describe_repeat(const ancf_scene *m, ancf_rank_probe *p, int first,
                           int k, long row, char *buf, size_t size,
                           ancf_error *err) {
  unsigned char *use = malloc((size_t)m->nmultipliers + 1);
  unsigned char *drop = calloc((size_t)m->nconstraints + 1, 1);
  int rc = use && drop ? ANCF_OK
                       : ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  int s = k, own = 0;
  if (rc == ANCF_OK)
    rc = repeated_joints(m, p, use, drop, first, k, row, &s, err);
  if (rc == ANCF_OK && s == k && first > 0) /* without the frame rows? */
    rc = probe_joints(m, p, use, 0, k, k, drop, row, &own, err);
  if (rc == ANCF_OK && s < k)
    name_joints(m, drop, s, k, buf, size);
  else if (rc == ANCF_OK)
    snprintf(buf, size, "%s",
             own || first == 0
                 ? "its own other rows"
                 : "the frame constraints of the rigid bodies it acts on "
                   "(their direction vectors a, b, c keep unit length and "
                   "right angles)");
  free(use);
  free(drop);
  return rc;
}

/* The body whose node constraint c is (one the loader adds). */
static int constraint_body(const ancf_scene *m, const ancf_constraint *c) {
  int nnz = c->type->jacobian_nnz(c), b = 0;
  int *rows = malloc(((size_t)nnz + 1) * sizeof(int));
  int *coords = malloc(((size_t)nnz + 1) * sizeof(int));
  if (rows && coords && nnz > 0) {
    c->type->jacobian_pattern(c, rows, coords);
    b = m->node_body[m->coord_node[coords[0]]];
  }
  free(rows);
  free(coords);
  return b;
}

/* A body's own frame rows that its boundary conditions make dependent. */
static int frame_redundant(loader *L, const ancf_constraint *c, int local) {
  int b = constraint_body(L->m, c);
  return ancf_fail(L->err, ANCF_ERR_INPUT,
                   "%s: body '%s': row %d of its frame constraints (%s) is "
                   "redundant: the body's boundary conditions fix part "
                   "of a direction vector (a, b or c), which leaves these "
                   "rows dependent; fix all three components of a "
                   "direction or none (hold the rotation by a joint)",
                   case_where(L, L->body_info[b].where), L->m->bodies[b].name,
                   local, c->type->name);
}

/* The joints together must have independent rows at the reference state
 * (else the saddle-point matrices of every solver are singular): the first
 * row that depends on the rows before it (in the order of the file, after
 * the bodies' own frame rows) is reported at its joint, with the earlier
 * joints it repeats. */
static int check_independent(loader *L, cnode *joints, int first) {
  ancf_constraint_set *cs;
  ancf_rank_probe *p = NULL;
  long row = -1;
  char repeats[600];
  ANCF_CALL(ancf_constraint_set_create(L->m, &cs, L->err));
  int rc = ancf_constraint_set_redundant_row(cs, &row, L->err);
  int local = 0, k = row >= 0 ? ancf_scene_constraint_of_row(L->m, row, &local)
                              : 0;
  if (rc == ANCF_OK && row >= 0 && k >= first)
    rc = ancf_rank_probe_create(cs, &p, L->err);
  if (rc == ANCF_OK && p)
    rc = describe_repeat(L->m, p, first, k, row, repeats, sizeof repeats,
                         L->err);
  ancf_rank_probe_free(p);
  ancf_constraint_set_free(cs);
  if (rc != ANCF_OK || row < 0)
    return rc;
  const ancf_constraint *c = &L->m->constraints[k];
  if (k < first || !joints)
    return frame_redundant(L, c, local);
  return ancf_fail(L->err, ANCF_ERR_INPUT,
                   "%s: joint '%s' (%s, row %d) is redundant: its constraint "
                   "is already imposed by %s (the rows are linearly "
                   "dependent at the reference state, so no solver could "
                   "find its multipliers); remove it, or hold the "
                   "coordinate by one joint or boundary condition only",
                   case_where(L, joints->items[k - first]), c->name,
                   c->type->name, local, repeats);
}

/* The constraints a body's nodes carry by their body type (a rigid body's
 * frame normalisation), with only the rows that hold a free coordinate
 * (the others a boundary condition settles). */
static int body_constraints(loader *L, int *cap) {
  const ancf_scene *m = L->m;
  for (int b = 0; b < m->nbodies; b++) {
    const char *kind = L->body_info[b].node_constraint;
    const ancf_body *bd = &m->bodies[b];
    if (kind) { /* its rows are constraints: the solver must take them */
      char what[160];
      snprintf(what, sizeof what, "body '%s' (its frame's %s rows) is",
               bd->name, kind);
      ANCF_CALL(case_require_solver(L, L->body_info[b].where,
                                    ANCF_SOLVER_HANDLES_JOINTS, what, NULL));
    }
    for (int k = bd->first_node; kind && k < bd->first_node + bd->nnodes;
         k++) {
      const ancf_constraint_type *T = ancf_constraint_type_find(kind);
      if (!T)
        return ancf_fail(L->err, ANCF_ERR_INTERNAL,
                         "no constraint kind '%s' compiled in", kind);
      /* one candidate of every row, then the rows with a free coordinate */
      ancf_node_ref node = {k, m->node_offset[k], m->node_ncoord[k],
                            m->q_ref + m->node_offset[k], m->node_body[k]};
      double all[6] = {0, 1, 2, 3, 4, 5}, keep[6];
      int nkeep = 0;
      for (int r = 0; r < 6; r++) {
        ancf_param_value v[2] = {{.present = 1, .nodes = &node, .nnodes = 1},
                                 {.present = 1, .numbers = all + r,
                                  .nnumbers = 1}};
        ancf_constraint one = {T, "", 0, NULL};
        ancf_constraint_args args = {v, 0.0};
        ancf_error why;
        int bad;
        if (T->build(&one, &args, &bad, &why) != ANCF_OK)
          return ancf_fail(L->err, why.code, "%s: body '%s': %s",
                           case_where(L, L->body_info[b].where), bd->name,
                           why.message);
        int nnz = T->jacobian_nnz(&one), rows[16], coords[16], free_coord = 0;
        T->jacobian_pattern(&one, rows, coords);
        for (int e = 0; e < nnz && e < 16; e++)
          free_coord |= m->dof_of_coord[coords[e]] >= 0;
        ancf_constraint_free(&one);
        if (free_coord)
          keep[nkeep++] = r;
      }
      if (nkeep == 0)
        continue;
      ancf_param_value v[2] = {{.present = 1, .nodes = &node, .nnodes = 1},
                               {.present = 1, .numbers = keep,
                                .nnumbers = nkeep}};
      ancf_constraint c;
      memset(&c, 0, sizeof c);
      c.type = T;
      snprintf(c.name, sizeof c.name, "%.40s.frame", bd->name);
      ancf_constraint_args args = {v, 0.0};
      ancf_error why;
      int bad;
      if (T->build(&c, &args, &bad, &why) != ANCF_OK)
        return ancf_fail(L->err, why.code, "%s: body '%s': %s",
                         case_where(L, L->body_info[b].where), bd->name,
                         why.message);
      int rc = joint_push(L, cap, &c);
      if (rc != ANCF_OK) {
        ancf_constraint_free(&c);
        return rc;
      }
    }
  }
  return ANCF_OK;
}

int case_load_joints(loader *L, cnode *joints) {
  int cap = 0;
  ANCF_CALL(body_constraints(L, &cap));
  int first = L->m->nconstraints;
  if (joints) {
    ANCF_CALL(case_expect_kind(L, joints, CN_SEQ, "joints"));
    for (int i = 0; i < joints->n; i++)
      ANCF_CALL(load_joint(L, joints->items[i], i, &cap));
  }
  return check_independent(L, joints, first);
}
