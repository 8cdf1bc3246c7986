/* case_initial_state.c - the initial_state: block (docs/case-format.md):
 * where a dynamic run starts and how its initial velocities are treated.
 *
 *   initial_state:
 *     static: {steps: 20, loads: [0], tolerance: 1e-12}   # optional
 *     velocities: check | project                         # default check
 *
 * static: the run starts from the converged state of a static solve of the
 * same scene (the static solver, load stepping or arc length, with these
 * options; its joints at t = 0), under every load at its factor at t = 0
 * (a sagged cable released), or under the listed loads (indices into
 * loads:, 0-based) at factor 1 (a pre-load the dynamics then drops),
 * stepped from 0. velocities: the given initial velocities must meet the
 * joints' velocity constraints (check), or are projected onto them.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/case/case_loader.h"

/* loads: [i, ...]: distinct indices into the scene's loads. */
static int read_load_list(loader *L, cnode *v) {
  ancf_case *c = L->c;
  ANCF_CALL(case_expect_kind(L, v, CN_SEQ, "initial_state.static.loads"));
  c->initial_static.loads = malloc(((size_t)v->n + 1) * sizeof(int));
  if (!c->initial_static.loads)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  for (int i = 0; i < v->n; i++) {
    int k;
    if (L->m->nloads == 0)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: the case has no loads to list",
                       case_where(L, v->items[i]));
    ANCF_CALL(case_read_int(L, v->items[i], "a load index", 0,
                            L->m->nloads - 1, &k));
    for (int j = 0; j < i; j++)
      if (c->initial_static.loads[j] == k)
        return ancf_fail(L->err, ANCF_ERR_INPUT,
                         "%s: load %d is listed twice",
                         case_where(L, v->items[i]), k);
    c->initial_static.loads[c->initial_static.nloads++] = k;
  }
  return ANCF_OK;
}

static int read_static(loader *L, cnode *st) {
  ancf_case *c = L->c;
  const char *prefix = "initial_state.static";
  ANCF_CALL(case_expect_kind(L, st, CN_MAP, prefix));
  const ancf_solver_type *S = ancf_solver_find("static");
  if (!S)
    return ancf_fail(L->err, ANCF_ERR_INTERNAL, "no static solver compiled in");
  ancf_options *o = &c->initial_static.options;
  memset(o, 0, sizeof *o);
  snprintf(o->block, sizeof o->block, "%s", prefix);
  snprintf(o->where, sizeof o->where, "%s", case_where(L, st));
  o->items = calloc((size_t)st->n + 2, sizeof(ancf_option));
  if (!o->items)
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  cnode *v = cn_get(st, "loads");
  if (v)
    ANCF_CALL(read_load_list(L, v));
  ANCF_CALL(case_options_from_map(L, st, prefix, NULL, "loads", o));
  for (int i = 0; i < o->n; i++)
    if (strcmp(o->items[i].key, "joint_time") == 0)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: the static solve of the initial state holds the "
                       "joints at t = 0 (the start of the run)",
                       o->items[i].key_where);
  /* the joints as at the start of the dynamic run */
  ancf_option *jt = &o->items[o->n++];
  snprintf(jt->key, sizeof jt->key, "joint_time");
  snprintf(jt->value, sizeof jt->value, "0");
  snprintf(jt->where, sizeof jt->where, "%s", case_where(L, st));
  snprintf(jt->key_where, sizeof jt->key_where, "%s", case_where(L, st));
  jt->is_number = 1;
  jt->number = 0.0;
  c->initial_static.solver = S;
  c->initial_static.present = 1;
  return S->configure(o, &c->initial_static.config, L->err);
}

int case_load_initial_state(loader *L, cnode *s) {
  if (!s)
    return ANCF_OK;
  ANCF_CALL(case_require_solver(L, s, ANCF_SOLVER_DYNAMIC, "initial_state is",
                                NULL));
  ANCF_CALL(case_expect_kind(L, s, CN_MAP, "initial_state"));
  cnode *v;
  if ((v = cn_get(s, "velocities"))) {
    ANCF_CALL(case_expect_kind(L, v, CN_SCALAR, "initial_state.velocities"));
    if (strcmp(v->scalar, "project") == 0)
      L->m->project_velocities = 1;
    else if (strcmp(v->scalar, "check") != 0)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: initial_state.velocities must be check (the "
                       "default: they must meet the joints) or project",
                       case_where(L, v));
  }
  if ((v = cn_get(s, "static")))
    ANCF_CALL(read_static(L, v));
  return cn_check_unused(s, "initial_state", "static, velocities", L->err);
}
