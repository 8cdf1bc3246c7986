/* case_kinds.c - the names a case file may use for each kind of thing
 * (element types, body types, joints, loads, force elements, friction laws,
 * solvers, probe kinds, contact primitives), taken from the registries and
 * the loader's own tables, never written out by hand. Messages, `ancf
 * kinds`, the Python package (ancf.kinds) and tests/check_docs_kinds.py
 * (every name is documented in docs/case-format.md) read them here. */
#include <string.h>

#include "constraints/constraint.h"
#include "engine/base/names.h"
#include "elements/element.h"
#include "engine/case/case_loader.h"
#include "engine/core/contact/contact.h"
#include "engine/core/force_element.h"
#include "engine/core/load.h"

void case_name_list(const char *const *names, char *buf, int size) {
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; names[i]; i++)
    ancf_names_append(buf, (size_t)size, &used, names[i]);
}

static void solver_list(char *buf, int size) {
  ancf_solver_list(buf, (size_t)size);
}

static const struct kind_category {
  const char *name;
  void (*list)(char *buf, int size);
} categories[] = {
    {"element", ancf_element_type_list},
    {"body", case_body_type_list},
    {"joint", ancf_constraint_type_list},
    {"load", ancf_load_type_list},
    {"force_element", ancf_force_type_list},
    {"friction", ancf_friction_type_list},
    {"contact_primitive", case_contact_primitive_list},
    {"solver", solver_list},
    {"probe", case_probe_kind_list},
    {NULL, NULL}};

int ancf_case_kinds(const char *category, char *buf, int size,
                    ancf_error *err) {
  if (!buf || size < 1)
    return ancf_fail(err, ANCF_ERR_INPUT, "ancf_kinds: no room for names");
  buf[0] = '\0';
  if (!category) { /* the categories themselves */
    const char *names[sizeof categories / sizeof categories[0]];
    int n = 0;
    for (const struct kind_category *c = categories; c->name; c++)
      names[n++] = c->name;
    names[n] = NULL;
    case_name_list(names, buf, size);
    return ANCF_OK;
  }
  for (const struct kind_category *c = categories; c->name; c++)
    if (strcmp(c->name, category) == 0) {
      c->list(buf, size);
      return ANCF_OK;
    }
  char known[256];
  ancf_case_kinds(NULL, known, sizeof known, NULL);
  return ancf_fail(err, ANCF_ERR_INPUT,
                   "unknown kind category '%s' (known: %s)", category,
                   known);
}
