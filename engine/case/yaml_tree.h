/* yaml_tree.h - the case file as a tree with positions, and numbers with
 * expressions. Private to the case loader (case_*.c): the only code that
 * knows YAML.
 *
 * libyaml parses the file (yaml_parser_load); the document is turned into a
 * small tree whose every node keeps its 1-based line and column, so that any
 * mistake is reported as `file:line:column: what is wrong`. libyaml accepts
 * duplicate keys and recursive aliases; the conversion rejects both.
 * Command-line overrides (--set a.b=v) replace or add scalars in the tree.
 *
 * Numbers may be written as expressions over the case's `parameters:` block:
 * + - * / ^, parentheses, pi, sqrt sin cos tan asin acos atan exp log abs,
 * e.g. `side: 0.022*pi*R`. Every result must be finite.
 */
#ifndef ANCF_YAML_TREE_H
#define ANCF_YAML_TREE_H

#include <stddef.h>

#include "engine/base/status.h"
#include "engine/base/strindex.h"
#include "engine/case/expr.h"

typedef enum { CN_SCALAR, CN_MAP, CN_SEQ } cn_kind;

typedef struct cnode {
  cn_kind kind;
  int line, col;         /* 1-based; 0 for a value from --set              */
  const char *origin;    /* file path, or the --set text                   */
  char *scalar;          /* CN_SCALAR                                      */
  int quoted;            /* scalar was quoted: a string, never a number    */
  int n, cap;            /* CN_MAP pairs / CN_SEQ items                    */
  char **keys;           /* CN_MAP                                         */
  struct cnode **keynodes; /* CN_MAP: the key scalars (for their position)  */
  struct cnode **items;  /* CN_MAP values / CN_SEQ items                   */
  unsigned char *used;   /* CN_MAP: key read by the loader                 */
  ancf_strindex index;   /* CN_MAP: keys -> their position (O(1) look-up)  */
} cnode;

/* Parses path into a tree. ANCF_ERR_INPUT with file:line:column on error. */
int cn_load_file(const char *path, cnode **root, ancf_error *err);
/* The same from a buffer (text[size], not NUL-terminated); path names it in
 * messages. */
int cn_load_buffer(const char *path, const char *text, size_t size,
                   cnode **root, ancf_error *err);
void cn_free(cnode *n);

/* Applies "a.b.c=value" (sequence items by index: bodies.0.elements=20). */
int cn_apply_set(cnode *root, const char *assignment, ancf_error *err);

/* "file:line:column" (or "--set a.b=v") of a node, into buf. */
const char *cn_where(const cnode *n, char *buf, int size);

/* Map look-up; marks the key used. NULL if absent. */
cnode *cn_get(cnode *map, const char *key);
/* Fails naming the first key of map no cn_get asked for, listing expected. */
int cn_check_unused(const cnode *map, const char *what, const char *expected,
                    ancf_error *err);

/* A scalar node as a finite number (literal or expression). */
int cn_number(const cnode *n, const cn_params *p, double *out,
              ancf_error *err);

#endif
