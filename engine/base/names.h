/* names.h - "a, b, c" lists of names, for messages and `ancf kinds`: every
 * registry's list function appends its entries' names with this. */
#ifndef ANCF_NAMES_H
#define ANCF_NAMES_H

#include <stddef.h>

/* Appends name to buf[size] (after ", " unless it is the first, *used ==
 * 0), advancing *used; truncates safely (buf stays NUL-terminated; once
 * full, further names are dropped). *used = 0 and buf[0] = 0 to start. */
void ancf_names_append(char *buf, size_t size, size_t *used, const char *name);

#endif
