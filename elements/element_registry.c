/* element_registry.c - the element types compiled in. A new element type is
 * one file in elements/ and one entry here (its declaration and its line in
 * the table; docs/architecture.md). */
#include <string.h>

#include "engine/base/names.h"
#include "elements/element.h"

extern const ancf_element_type ancf_beam_element;
extern const ancf_element_type ancf_shell_element;
extern const ancf_element_type ancf_rigid_element;

static const ancf_element_type *const ancf_element_types[] = {
    &ancf_beam_element, &ancf_shell_element, &ancf_rigid_element, NULL};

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
