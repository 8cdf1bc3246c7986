/* yaml_tree.c - libyaml document -> positioned tree, overrides, and
 * numbers (literals or expressions, expr.h). See yaml_tree.h. */
#include "engine/case/yaml_tree.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "engine/base/file.h"

#define CN_MAX_DEPTH 64
#define CN_MAX_NODES 2000000 /* guards against alias expansion bombs */

static char *cn_strdup(const char *s) {
  size_t n = strlen(s) + 1;
  char *d = malloc(n);
  if (d)
    memcpy(d, s, n);
  return d;
}

const char *cn_where(const cnode *n, char *buf, int size) {
  if (!n)
    snprintf(buf, (size_t)size, "?");
  else if (n->line == 0)
    snprintf(buf, (size_t)size, "--set %s", n->origin);
  else
    snprintf(buf, (size_t)size, "%s:%d:%d", n->origin, n->line, n->col);
  return buf;
}

void cn_free(cnode *n) {
  if (!n)
    return;
  free(n->scalar);
  for (int i = 0; i < n->n; i++) {
    if (n->keys)
      free(n->keys[i]);
    if (n->keynodes)
      cn_free(n->keynodes[i]);
    cn_free(n->items[i]);
  }
  free(n->keys);
  free(n->keynodes);
  free(n->items);
  free(n->used);
  ancf_strindex_free(&n->index);
  free(n);
}

static cnode *cn_new(cn_kind kind, int line, int col, const char *origin) {
  cnode *n = calloc(1, sizeof *n);
  if (!n)
    return NULL;
  n->kind = kind;
  n->line = line;
  n->col = col;
  n->origin = origin;
  return n;
}

static int cn_push(cnode *n, const char *key, cnode *keynode, cnode *item) {
  if (n->n == n->cap) {
    int cap = n->cap ? 2 * n->cap : 4;
    cnode **items = realloc(n->items, (size_t)cap * sizeof *items);
    if (!items)
      return ANCF_ERR_MEMORY;
    n->items = items;
    if (n->kind == CN_MAP) {
      char **keys = realloc(n->keys, (size_t)cap * sizeof *keys);
      if (!keys)
        return ANCF_ERR_MEMORY;
      n->keys = keys;
      cnode **kn = realloc(n->keynodes, (size_t)cap * sizeof *kn);
      if (!kn)
        return ANCF_ERR_MEMORY;
      n->keynodes = kn;
      unsigned char *used = realloc(n->used, (size_t)cap);
      if (!used)
        return ANCF_ERR_MEMORY;
      n->used = used;
    }
    n->cap = cap;
  }
  if (n->kind == CN_MAP) {
    n->keys[n->n] = cn_strdup(key);
    if (!n->keys[n->n] || ancf_strindex_add(&n->index, n->keys, n->n))
      return ANCF_ERR_MEMORY;
    n->keynodes[n->n] = keynode;
    n->used[n->n] = 0;
  }
  n->items[n->n++] = item;
  return ANCF_OK;
}

typedef struct cn_build {
  yaml_document_t *doc;
  const char *origin;
  long count;
  ancf_error *err;
  int stack[CN_MAX_DEPTH + 2]; /* node indices on the path from the root */
} cn_build;

static int cn_convert(cn_build *b, int index, int depth, cnode **out);

/* A scalar node as a CN_SCALAR cnode (NUL characters refused). */
static int cn_convert_scalar(cn_build *b, yaml_node_t *y, int line, int col,
                             cnode **out) {
  cnode *n = cn_new(CN_SCALAR, line, col, b->origin);
  if (!n)
    return ancf_fail(b->err, ANCF_ERR_MEMORY, "out of memory");
  n->scalar = malloc(y->data.scalar.length + 1);
  if (!n->scalar) {
    cn_free(n);
    return ancf_fail(b->err, ANCF_ERR_MEMORY, "out of memory");
  }
  memcpy(n->scalar, y->data.scalar.value, y->data.scalar.length);
  n->scalar[y->data.scalar.length] = '\0';
  if (strlen(n->scalar) != y->data.scalar.length) {
    cn_free(n);
    return ancf_fail(b->err, ANCF_ERR_INPUT,
                     "%s:%d:%d: a NUL character inside a scalar", b->origin,
                     line, col);
  }
  n->quoted = y->data.scalar.style != YAML_PLAIN_SCALAR_STYLE;
  *out = n;
  return ANCF_OK;
}

/* A sequence node as a CN_SEQ cnode, its items converted one level deeper. */
static int cn_convert_sequence(cn_build *b, yaml_node_t *y, int depth,
                               int line, int col, cnode **out) {
  cnode *n = cn_new(CN_SEQ, line, col, b->origin);
  if (!n)
    return ancf_fail(b->err, ANCF_ERR_MEMORY, "out of memory");
  for (yaml_node_item_t *it = y->data.sequence.items.start;
       it < y->data.sequence.items.top; it++) {
    cnode *c;
    int rc = cn_convert(b, *it, depth + 1, &c);
    if (rc == ANCF_OK && cn_push(n, NULL, NULL, c) != ANCF_OK) {
      cn_free(c);
      rc = ancf_fail(b->err, ANCF_ERR_MEMORY, "out of memory");
    }
    if (rc != ANCF_OK) {
      cn_free(n);
      return rc;
    }
  }
  *out = n;
  return ANCF_OK;
}

/* A mapping node as a CN_MAP cnode: scalar keys, no duplicates, the values
 * converted one level deeper. */
static int cn_convert_mapping(cn_build *b, yaml_node_t *y, int depth,
                              int line, int col, cnode **out) {
  cnode *n = cn_new(CN_MAP, line, col, b->origin);
  if (!n)
    return ancf_fail(b->err, ANCF_ERR_MEMORY, "out of memory");
  for (yaml_node_pair_t *p = y->data.mapping.pairs.start;
       p < y->data.mapping.pairs.top; p++) {
    cnode *k = NULL, *v = NULL;
    int rc = cn_convert(b, p->key, depth + 1, &k);
    if (rc == ANCF_OK && k->kind != CN_SCALAR)
      rc = ancf_fail(b->err, ANCF_ERR_INPUT,
                     "%s:%d:%d: a mapping key must be a plain word",
                     b->origin, k->line, k->col);
    if (rc == ANCF_OK) {
      int i = ancf_strindex_find(&n->index, n->keys, n->n, k->scalar);
      if (i >= 0)
        rc = ancf_fail(b->err, ANCF_ERR_INPUT,
                       "%s:%d:%d: duplicate key '%s' (first at line %d)",
                       b->origin, k->line, k->col, k->scalar,
                       n->keynodes[i]->line);
    }
    if (rc == ANCF_OK)
      rc = cn_convert(b, p->value, depth + 1, &v);
    if (rc == ANCF_OK && cn_push(n, k->scalar, k, v) != ANCF_OK)
      rc = ancf_fail(b->err, ANCF_ERR_MEMORY, "out of memory");
    if (rc != ANCF_OK) {
      cn_free(k);
      cn_free(v);
      cn_free(n);
      return rc;
    }
  }
  *out = n;
  return ANCF_OK;
}

/* Node index of the document as a cnode tree: guards against recursive
 * aliases, deep nesting and alias expansion bombs, then converts by kind. */
static int cn_convert(cn_build *b, int index, int depth, cnode **out) {
  yaml_node_t *y = yaml_document_get_node(b->doc, index);
  *out = NULL;
  if (!y)
    return ancf_fail(b->err, ANCF_ERR_INPUT, "%s: empty case file", b->origin);
  int line = (int)y->start_mark.line + 1, col = (int)y->start_mark.column + 1;
  for (int d = 0; d < depth; d++)
    if (b->stack[d] == index)
      return ancf_fail(b->err, ANCF_ERR_INPUT,
                       "%s:%d:%d: recursive alias: this node contains itself",
                       b->origin, line, col);
  if (depth > CN_MAX_DEPTH)
    return ancf_fail(b->err, ANCF_ERR_INPUT,
                     "%s:%d:%d: nesting deeper than %d levels", b->origin, line,
                     col, CN_MAX_DEPTH);
  b->stack[depth] = index;
  if (++b->count > CN_MAX_NODES) {
    /* report the top-level value whose aliases expand without bound */
    yaml_node_t *top = yaml_document_get_node(b->doc, b->stack[depth > 0]);
    return ancf_fail(b->err, ANCF_ERR_INPUT,
                     "%s:%d:%d: more than %d YAML nodes after alias expansion",
                     b->origin, (int)top->start_mark.line + 1,
                     (int)top->start_mark.column + 1, CN_MAX_NODES);
  }
  if (y->type == YAML_SCALAR_NODE)
    return cn_convert_scalar(b, y, line, col, out);
  if (y->type == YAML_SEQUENCE_NODE)
    return cn_convert_sequence(b, y, depth, line, col, out);
  if (y->type == YAML_MAPPING_NODE)
    return cn_convert_mapping(b, y, depth, line, col, out);
  return ancf_fail(b->err, ANCF_ERR_INPUT, "%s:%d:%d: empty YAML node",
                   b->origin, line, col);
}

#define CN_MAX_FILE_BYTES (64L << 20)

/* libyaml's time grows with the square of the flow-collection depth
 * ([[[[...), and the tree depth is only checked after loading: reject deep
 * flow nesting first, with its position (quotes and comments skipped). */
static int cn_check_flow_depth(const char *text, long n, const char *path,
                               ancf_error *err) {
  int depth = 0, line = 1, col = 0;
  char quote = 0;
  int comment = 0;
  for (long i = 0; i < n; i++) {
    char c = text[i];
    col++;
    if (c == '\n') {
      line++;
      col = 0;
      comment = 0;
      continue;
    }
    if (comment)
      continue;
    if (quote) {
      if (c == quote)
        quote = 0;
      continue;
    }
    if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t'))
      comment = 1;
    else if (c == '\'' || c == '"')
      quote = c;
    else if (c == '[' || c == '{') {
      if (++depth > CN_MAX_DEPTH)
        return ancf_fail(err, ANCF_ERR_INPUT,
                         "%s:%d:%d: nesting deeper than %d levels", path, line,
                         col, CN_MAX_DEPTH);
    } else if ((c == ']' || c == '}') && depth > 0)
      depth--;
  }
  return ANCF_OK;
}

int cn_load_file(const char *path, cnode **root, ancf_error *err) {
  *root = NULL;
  char why[200];
  long long bytes;
  FILE *f = ancf_open_regular(path, CN_MAX_FILE_BYTES, &bytes, why, sizeof why);
  if (!f)
    return ancf_fail(err, ANCF_ERR_INPUT, "%s: cannot read the case file: %s",
                     path, why);
  size_t cap = 1 << 16, n = 0;
  char *text = malloc(cap);
  while (text) {
    n += fread(text + n, 1, cap - n, f);
    if (n < cap || cap > (size_t)CN_MAX_FILE_BYTES)
      break;
    char *bigger = realloc(text, 2 * cap);
    if (!bigger) {
      free(text);
      text = NULL;
      break;
    }
    text = bigger;
    cap *= 2;
  }
  fclose(f);
  if (!text)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory reading %s", path);
  int rc = cn_load_buffer(path, text, n, root, err);
  free(text);
  return rc;
}

int cn_load_buffer(const char *path, const char *text, size_t size,
                   cnode **root, ancf_error *err) {
  *root = NULL;
  long n = (long)size;
  if (size > (size_t)CN_MAX_FILE_BYTES)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s: the case file is larger than %ld MiB", path,
                     CN_MAX_FILE_BYTES >> 20);
  int prc = cn_check_flow_depth(text, n, path, err);
  if (prc != ANCF_OK)
    return prc;
  yaml_parser_t parser;
  yaml_document_t doc;
  if (!yaml_parser_initialize(&parser))
    return ancf_fail(err, ANCF_ERR_MEMORY, "cannot initialise libyaml");
  yaml_parser_set_input_string(&parser, (const unsigned char *)text,
                               (size_t)n);
  int rc = ANCF_OK;
  if (!yaml_parser_load(&parser, &doc)) {
    if (parser.error == YAML_READER_ERROR) {
      /* an encoding error (NUL, a control character, bad UTF-8): libyaml
       * gives its byte offset, not a mark; count lines to it */
      size_t at = parser.problem_offset < size ? parser.problem_offset : size;
      int line = 1, col = 1;
      for (size_t i = 0; i < at; i++) {
        if (text[i] == '\n') {
          line++;
          col = 1;
        } else if (((unsigned char)text[i] & 0xC0) != 0x80) {
          col++; /* a character (not a UTF-8 continuation byte) */
        }
      }
      rc = ancf_fail(err, ANCF_ERR_INPUT,
                     "%s:%d:%d: %s (byte 0x%02x at offset %zu): a case file "
                     "is UTF-8 text without control characters",
                     path, line, col,
                     parser.problem ? parser.problem : "unreadable byte",
                     at < size ? (unsigned char)text[at] : 0, at);
    } else if (parser.context)
      rc = ancf_fail(err, ANCF_ERR_INPUT,
                     "%s:%d:%d: YAML syntax error: %s (%s at %d:%d)", path,
                     (int)parser.problem_mark.line + 1,
                     (int)parser.problem_mark.column + 1,
                     parser.problem ? parser.problem : "unknown",
                     parser.context, (int)parser.context_mark.line + 1,
                     (int)parser.context_mark.column + 1);
    else
      rc = ancf_fail(err, ANCF_ERR_INPUT, "%s:%d:%d: YAML syntax error: %s",
                     path, (int)parser.problem_mark.line + 1,
                     (int)parser.problem_mark.column + 1,
                     parser.problem ? parser.problem : "unknown");
  } else {
    if (!yaml_document_get_root_node(&doc)) {
      rc = ancf_fail(err, ANCF_ERR_INPUT, "%s:1:1: the case file is empty",
                     path);
    } else {
      cn_build b;
      memset(&b, 0, sizeof b);
      b.doc = &doc;
      b.origin = path;
      b.err = err;
      rc = cn_convert(&b, 1, 0, root);
      if (rc == ANCF_OK && (*root)->kind != CN_MAP) {
        rc = ancf_fail(err, ANCF_ERR_INPUT,
                       "%s:%d:%d: the case file must be a mapping of keys "
                       "(case:, bodies:, ...)",
                       path, (*root)->line, (*root)->col);
        cn_free(*root);
        *root = NULL;
      }
      /* A second document in the file is a mistake: say so. */
      if (rc == ANCF_OK) {
        yaml_document_t doc2;
        if (yaml_parser_load(&parser, &doc2)) {
          if (yaml_document_get_root_node(&doc2))
            rc = ancf_fail(err, ANCF_ERR_INPUT,
                           "%s:%d:%d: a second YAML document ('---'): one case "
                           "per file",
                           path, (int)doc2.start_mark.line + 1,
                           (int)doc2.start_mark.column + 1);
          yaml_document_delete(&doc2);
        } else {
          rc = ancf_fail(err, ANCF_ERR_INPUT,
                         "%s:%d:%d: YAML syntax error: %s", path,
                         (int)parser.problem_mark.line + 1,
                         (int)parser.problem_mark.column + 1,
                         parser.problem ? parser.problem : "unknown");
        }
        if (rc != ANCF_OK) {
          cn_free(*root);
          *root = NULL;
        }
      }
    }
    yaml_document_delete(&doc);
  }
  yaml_parser_delete(&parser);
  return rc;
}

cnode *cn_get(cnode *map, const char *key) {
  if (!map || map->kind != CN_MAP)
    return NULL;
  int i = ancf_strindex_find(&map->index, map->keys, map->n, key);
  if (i < 0)
    return NULL;
  map->used[i] = 1;
  return map->items[i];
}

int cn_check_unused(const cnode *map, const char *what, const char *expected,
                    ancf_error *err) {
  if (!map || map->kind != CN_MAP)
    return ANCF_OK;
  for (int i = 0; i < map->n; i++)
    if (!map->used[i]) {
      char w[1100];
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "%s: unknown key '%s' in %s (expected one of: %s)",
                       cn_where(map->keynodes[i], w, sizeof w), map->keys[i],
                       what, expected);
    }
  return ANCF_OK;
}

/* --set a.b.c=value: walks maps by key and sequences by index; the last key
 * is replaced or added (a mapping gains it). */
int cn_apply_set(cnode *root, const char *assignment, ancf_error *err) {
  const char *eq = strchr(assignment, '=');
  if (!eq || eq == assignment)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "--set %s: expected KEY=VALUE, e.g. --set solver.steps=50",
                     assignment);
  char path[512];
  size_t plen = (size_t)(eq - assignment);
  if (plen >= sizeof path)
    return ancf_fail(err, ANCF_ERR_INPUT, "--set %s: key too long", assignment);
  memcpy(path, assignment, plen);
  path[plen] = '\0';
  const char *value = eq + 1;
  cnode *cur = root;
  char *save = NULL;
  char *tok = strtok_r(path, ".", &save);
  while (tok) {
    char *next = strtok_r(NULL, ".", &save);
    if (cur->kind == CN_SEQ) {
      char *end;
      long idx = strtol(tok, &end, 10);
      if (*end || idx < 0 || idx >= cur->n)
        return ancf_fail(err, ANCF_ERR_INPUT,
                         "--set %s: '%s' is not an index of a list of %d items",
                         assignment, tok, cur->n);
      if (!next) {
        if (cur->items[idx]->kind != CN_SCALAR)
          return ancf_fail(err, ANCF_ERR_INPUT,
                           "--set %s: only scalar values can be set",
                           assignment);
        char *s = cn_strdup(value);
        if (!s)
          return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
        free(cur->items[idx]->scalar);
        cur->items[idx]->scalar = s;
        cur->items[idx]->line = 0;
        cur->items[idx]->origin = assignment;
        cur->items[idx]->quoted = 0;
        return ANCF_OK;
      }
      cur = cur->items[idx];
    } else if (cur->kind == CN_MAP) {
      int found = -1;
      for (int i = 0; i < cur->n; i++)
        if (strcmp(cur->keys[i], tok) == 0)
          found = i;
      if (!next) {
        if (found >= 0 && cur->items[found]->kind != CN_SCALAR)
          return ancf_fail(err, ANCF_ERR_INPUT,
                           "--set %s: '%s' is not a scalar; set its keys one "
                           "by one",
                           assignment, tok);
        cnode *v = cn_new(CN_SCALAR, 0, 0, assignment);
        if (!v || !(v->scalar = cn_strdup(value))) {
          cn_free(v);
          return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
        }
        if (found >= 0) {
          cn_free(cur->items[found]);
          cur->items[found] = v;
        } else {
          cnode *k = cn_new(CN_SCALAR, 0, 0, assignment);
          if (!k || !(k->scalar = cn_strdup(tok)) ||
              cn_push(cur, tok, k, v) != ANCF_OK) {
            cn_free(k);
            cn_free(v);
            return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
          }
        }
        return ANCF_OK;
      }
      if (found < 0) {
        /* a missing block (e.g. output:) is created as an empty mapping */
        cnode *k = cn_new(CN_SCALAR, 0, 0, assignment);
        cnode *v = cn_new(CN_MAP, 0, 0, assignment);
        if (!k || !v || !(k->scalar = cn_strdup(tok)) ||
            cn_push(cur, tok, k, v) != ANCF_OK) {
          cn_free(k);
          cn_free(v);
          return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
        }
        found = cur->n - 1;
      }
      cur = cur->items[found];
    } else {
      return ancf_fail(err, ANCF_ERR_INPUT,
                       "--set %s: '%s' is inside a scalar", assignment, tok);
    }
    tok = next;
  }
  return ancf_fail(err, ANCF_ERR_INPUT, "--set %s: empty key", assignment);
}

int cn_number(const cnode *n, const cn_params *p, double *out,
              ancf_error *err) {
  char w[1100];
  if (!n)
    return ancf_fail(err, ANCF_ERR_INTERNAL, "cn_number on a missing node");
  if (n->kind != CN_SCALAR)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s: expected a number, found a %s", cn_where(n, w, sizeof w),
                     n->kind == CN_MAP ? "mapping" : "list");
  if (n->quoted)
    return ancf_fail(err, ANCF_ERR_INPUT,
                     "%s: expected a number, found the quoted string \"%s\"",
                     cn_where(n, w, sizeof w), n->scalar);
  const char *s = n->scalar;
  if (strcmp(s, ".nan") == 0 || strcmp(s, ".NaN") == 0 ||
      strcmp(s, ".NAN") == 0 || strstr(s, ".inf") || strstr(s, ".Inf") ||
      strstr(s, ".INF"))
    return ancf_fail(err, ANCF_ERR_INPUT, "%s: '%s' is not a finite number",
                     cn_where(n, w, sizeof w), s);
  if (*s == '\0')
    return ancf_fail(err, ANCF_ERR_INPUT, "%s: expected a number, found nothing",
                     cn_where(n, w, sizeof w));
  char why[300];
  if (cn_eval(s, p, out, why, sizeof why) != ANCF_OK)
    return ancf_fail(err, ANCF_ERR_INPUT, "%s: '%.80s%s' is not a number: %.300s",
                     cn_where(n, w, sizeof w), s, strlen(s) > 80 ? "..." : "",
                     why);
  return ANCF_OK;
}
