/* case_forces.c - the force_elements: block (docs/case-format.md): each
 * entry's `type` names a force-element kind of the registry
 * (engine/core/force_element.h) and `name` names it for summary.json and
 * the force_element probe; the kind's parameter table says which keys it
 * reads (case_params.c resolves them) and its build op fills the element.
 * A new kind needs nothing here. The block is read after joints:, so a
 * kind may name a joint. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/case/case_loader.h"

static int force_one(loader *L, cnode *f, int index, int *cap) {
  ancf_scene *m = L->m;
  cnode *type, *name;
  ANCF_CALL(case_expect_kind(L, f, CN_MAP, "a force element"));
  ANCF_CALL(case_need(L, f, "type", "a force element", &type));
  ANCF_CALL(case_expect_kind(L, type, CN_SCALAR, "force element type"));
  const ancf_force_type *T = ancf_force_type_find(type->scalar);
  if (!T) {
    char known[256];
    ancf_force_type_list(known, sizeof known);
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: unknown force element type '%s' (%s)",
                     case_where(L, type), type->scalar, known);
  }
  ancf_force_element fe;
  memset(&fe, 0, sizeof fe);
  fe.type = T;
  snprintf(fe.name, sizeof fe.name, "force_%d", index);
  if ((name = cn_get(f, "name"))) {
    ANCF_CALL(case_read_name(L, name, "force element name", fe.name));
    for (int k = 0; k < m->nforces; k++)
      if (strcmp(m->forces[k].name, fe.name) == 0)
        return ancf_fail(L->err, ANCF_ERR_INPUT,
                         "%s: a second force element named '%s'",
                         case_where(L, name), fe.name);
  }
  char what[96];
  snprintf(what, sizeof what, "a %s force element", T->name);
  case_params P;
  int rc = case_read_params(L, f, what, "type, name", T->params, &P);
  if (rc == ANCF_OK) {
    ancf_error why;
    int bad = -1;
    if (T->build(&fe, m, P.v, &bad, &why) != ANCF_OK) {
      rc = why.code == ANCF_ERR_INPUT ? case_param_error(L, &P, f, bad, &why)
                                      : (*L->err = why, why.code);
      if (T->free_data)
        T->free_data(fe.data);
    }
  }
  case_params_free(&P);
  if (rc != ANCF_OK)
    return rc;
  if (case_grow((void **)&m->forces, sizeof fe, cap, m->nforces + 1)) {
    if (T->free_data)
      T->free_data(fe.data);
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  }
  m->forces[m->nforces++] = fe;
  return ANCF_OK;
}

int case_load_force_elements(loader *L, cnode *forces) {
  if (!forces)
    return ANCF_OK;
  ANCF_CALL(case_expect_kind(L, forces, CN_SEQ, "force_elements"));
  int cap = 0;
  for (int i = 0; i < forces->n; i++)
    ANCF_CALL(force_one(L, forces->items[i], i, &cap));
  return ANCF_OK;
}
