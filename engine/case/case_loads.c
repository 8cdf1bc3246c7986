/* case_loads.c - the loads: block (docs/case-format.md): each load's `type`
 * names a load type of the registry (engine/core/load.h); its parameter
 * table says which keys it reads (case_params.c resolves them) and its
 * build op makes the scene's loads (one or more). A new load type needs
 * nothing here. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/case/case_loader.h"

typedef struct load_emitter {
  loader *L;
  int *cap;
} load_emitter;

/* A load made by a type's build: appended, with its own copy of the ramp. */
static int emit_load(void *ctx, const ancf_load *ld) {
  load_emitter *E = ctx;
  ancf_scene *m = E->L->m;
  if (case_grow((void **)&m->loads, sizeof *ld, E->cap, m->nloads + 1))
    return ancf_fail(E->L->err, ANCF_ERR_MEMORY, "out of memory");
  ancf_load *dst = &m->loads[m->nloads];
  *dst = *ld;
  if (ancf_ramp_copy(&dst->ramp, &ld->ramp) != ANCF_OK)
    return ancf_fail(E->L->err, ANCF_ERR_MEMORY, "out of memory");
  m->nloads++;
  return ANCF_OK;
}

static int load_one(loader *L, cnode *ld, int *cap) {
  cnode *type;
  ANCF_CALL(case_expect_kind(L, ld, CN_MAP, "a load"));
  ANCF_CALL(case_need(L, ld, "type", "a load", &type));
  ANCF_CALL(case_expect_kind(L, type, CN_SCALAR, "load type"));
  const ancf_load_type *T = ancf_load_type_find(type->scalar);
  if (!T) {
    char known[256];
    ancf_load_type_list(known, sizeof known);
    return ancf_fail(L->err, ANCF_ERR_INPUT, "%s: unknown load type '%s' (%s)",
                     case_where(L, type), type->scalar, known);
  }
  char what[96];
  snprintf(what, sizeof what, "a %s load", T->name);
  case_params P;
  int rc = case_read_params(L, ld, what, "type", T->params, &P);
  if (rc == ANCF_OK) {
    load_emitter E = {L, cap};
    ancf_error why;
    int bad = -1;
    int first = L->m->nloads;
    if (T->build(L->m, P.v, emit_load, &E, &bad, &why) != ANCF_OK)
      rc = why.code == ANCF_ERR_INPUT ? case_param_error(L, &P, ld, bad, &why)
                                      : (*L->err = why, why.code);
    /* a magnitude that overflows (|F| of [0, 1e308, 1e308]) would only show
     * as a residual scale of inf and a misleading "stalled" hint later */
    for (int k = first; rc == ANCF_OK && !T->constant_force &&
                        k < L->m->nloads;
         k++) {
      const ancf_load *l = &L->m->loads[k];
      double size = T->size(l, L->m, 1.0, L->m->length_scale, NULL);
      if (!isfinite(size))
        rc = ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: the load's magnitude overflows (it is not a "
                       "finite number at load factor 1): give components "
                       "below about 1e150",
                       case_where(L, ld));
    }
  }
  case_params_free(&P);
  return rc;
}

int case_load_loads(loader *L, cnode *loads) {
  if (!loads)
    return ANCF_OK;
  ANCF_CALL(case_expect_kind(L, loads, CN_SEQ, "loads"));
  int cap = 0;
  for (int i = 0; i < loads->n; i++)
    ANCF_CALL(load_one(L, loads->items[i], &cap));
  L->c->nload_entries = loads->n;
  return ANCF_OK;
}
