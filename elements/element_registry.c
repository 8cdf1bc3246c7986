/* element_registry.c - the element types compiled in. A new element type is
 * one file in elements/ and one entry here (its declaration and its line in
 * the table; docs/architecture.md). Their order is the VTU's element_type
 * numbering (ancf_element_type_index): a new type goes at the end. */
#include <string.h>

#include "engine/base/names.h"
#include "elements/element.h"

extern const ancf_element_type ancf_beam_element;
extern const ancf_element_type ancf_shell_element;
extern const ancf_element_type ancf_rigid_element;
extern const ancf_element_type ancf_truss_element;

static const ancf_element_type *const ancf_element_types[] = {
    &ancf_beam_element, &ancf_shell_element, &ancf_rigid_element,
    &ancf_truss_element, NULL};

const ancf_element_type *ancf_element_type_find(const char *name) {
  for (int i = 0; ancf_element_types[i]; i++)
    if (strcmp(ancf_element_types[i]->name, name) == 0)
      return ancf_element_types[i];
  return NULL;
}

void ancf_element_type_list(char *buf, int size) {
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; ancf_element_types[i]; i++)
    ancf_names_append(buf, (size_t)size, &used, ancf_element_types[i]->name);
}

const ancf_element_type *ancf_element_type_at(int i) {
  int n = (int)(sizeof ancf_element_types / sizeof ancf_element_types[0]) - 1;
  return i >= 0 && i < n ? ancf_element_types[i] : NULL;
}

int ancf_element_type_index(const ancf_element_type *T) {
  for (int i = 0; ancf_element_types[i]; i++)
    if (ancf_element_types[i] == T)
      return i + 1;
  return 0;
}
