/* expr.c - numbers written as expressions over named parameters (see
 * expr.h): a recursive-descent parser of + - * / ^, parentheses, unary
 * minus, pi and the functions sqrt sin cos tan asin acos atan exp log abs,
 * depth-limited. */
#include "engine/case/expr.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/base/status.h"

static char *expr_strdup(const char *s) {
  size_t n = strlen(s) + 1;
  char *d = malloc(n);
  if (d)
    memcpy(d, s, n);
  return d;
}


void cn_params_free(cn_params *p) {
  for (int i = 0; i < p->n; i++)
    free(p->names[i]);
  free(p->names);
  free(p->values);
  ancf_strindex_free(&p->index);
  memset(p, 0, sizeof *p);
}

int cn_params_set(cn_params *p, const char *name, double v) {
  int at = ancf_strindex_find(&p->index, p->names, p->n, name);
  if (at >= 0) {
    p->values[at] = v;
    return ANCF_OK;
  }
  if (p->n == p->cap) {
    int cap = p->cap ? 2 * p->cap : 8;
    char **names = realloc(p->names, (size_t)cap * sizeof *names);
    if (!names)
      return ANCF_ERR_MEMORY;
    p->names = names;
    double *values = realloc(p->values, (size_t)cap * sizeof *values);
    if (!values)
      return ANCF_ERR_MEMORY;
    p->values = values;
    p->cap = cap;
  }
  p->names[p->n] = expr_strdup(name);
  if (!p->names[p->n] || ancf_strindex_add(&p->index, p->names, p->n))
    return ANCF_ERR_MEMORY;
  p->values[p->n++] = v;
  return ANCF_OK;
}

typedef struct cn_lexer {
  const char *s;
  const cn_params *p;
  char *why;
  int whysize;
  int failed;
  int depth;
} cn_lexer;

static double cn_expr(cn_lexer *L);

static void cn_skip(cn_lexer *L) {
  while (*L->s == ' ' || *L->s == '\t')
    L->s++;
}

static double cn_fail_expr(cn_lexer *L, const char *fmt, const char *arg) {
  if (!L->failed)
    snprintf(L->why, (size_t)L->whysize, fmt, arg);
  L->failed = 1;
  return 0.0;
}

static double cn_primary(cn_lexer *L) {
  cn_skip(L);
  if (++L->depth > 200)
    return cn_fail_expr(L, "expression nested too deeply%s", "");
  double v = 0.0;
  if (*L->s == '(') {
    L->s++;
    v = cn_expr(L);
    cn_skip(L);
    if (*L->s != ')')
      return cn_fail_expr(L, "missing ')'%s", "");
    L->s++;
  } else if (isdigit((unsigned char)*L->s) || *L->s == '.') {
    if (L->s[0] == '0' && (L->s[1] == 'x' || L->s[1] == 'X'))
      return cn_fail_expr(L, "hexadecimal numbers are not accepted%s", "");
    char *end;
    v = strtod(L->s, &end);
    if (end == L->s)
      return cn_fail_expr(L, "cannot read a number at '%.40s'", L->s);
    L->s = end;
  } else if (isalpha((unsigned char)*L->s) || *L->s == '_') {
    char name[64];
    int k = 0;
    while ((isalnum((unsigned char)*L->s) || *L->s == '_') && k < 63)
      name[k++] = *L->s++;
    name[k] = '\0';
    cn_skip(L);
    if (*L->s == '(') {
      static const char *const fn[] = {"sqrt", "sin",  "cos", "tan",
                                       "asin", "acos", "atan", "exp",
                                       "log",  "abs",  NULL};
      int which = -1;
      for (int i = 0; fn[i]; i++)
        if (strcmp(fn[i], name) == 0)
          which = i;
      if (which < 0)
        return cn_fail_expr(L,
                            "unknown function '%s' (known: sqrt sin cos tan "
                            "asin acos atan exp log abs)",
                            name);
      L->s++;
      double a = cn_expr(L);
      cn_skip(L);
      if (*L->s != ')')
        return cn_fail_expr(L, "missing ')' after the argument of %s", name);
      L->s++;
      switch (which) {
      case 0: v = sqrt(a); break;
      case 1: v = sin(a); break;
      case 2: v = cos(a); break;
      case 3: v = tan(a); break;
      case 4: v = asin(a); break;
      case 5: v = acos(a); break;
      case 6: v = atan(a); break;
      case 7: v = exp(a); break;
      case 8: v = log(a); break;
      default: v = fabs(a); break;
      }
    } else if (strcmp(name, "pi") == 0) {
      v = 3.14159265358979323846;
    } else {
      int at = L->p ? ancf_strindex_find(&L->p->index, L->p->names,
                                         L->p->n, name)
                    : -1;
      int found = at >= 0;
      if (found)
        v = L->p->values[at];
      if (!found) {
        if (strcmp(name, "nan") == 0 || strcmp(name, "inf") == 0 ||
            strcmp(name, "NaN") == 0 || strcmp(name, "Inf") == 0)
          return cn_fail_expr(L, "'%s' is not a finite number", name);
        return cn_fail_expr(L,
                            "unknown name '%s' (define it under parameters:)",
                            name);
      }
    }
  } else if (*L->s == '\0') {
    return cn_fail_expr(L, "expression ends too early%s", "");
  } else {
    return cn_fail_expr(L, "unexpected character at '%.40s'", L->s);
  }
  L->depth--;
  return v;
}

static double cn_unary(cn_lexer *L) {
  cn_skip(L);
  if (L->failed)
    return 0.0;
  if (++L->depth > 200)
    return cn_fail_expr(L, "expression nested too deeply%s", "");
  double v;
  if (*L->s == '-') {
    L->s++;
    v = -cn_unary(L);
  } else if (*L->s == '+') {
    L->s++;
    v = cn_unary(L);
  } else {
    v = cn_primary(L);
    cn_skip(L);
    if (*L->s == '^') { /* right-associative, binds tighter than unary minus */
      L->s++;
      double e = cn_unary(L);
      v = pow(v, e);
    }
  }
  L->depth--;
  return v;
}

static double cn_term(cn_lexer *L) {
  double v = cn_unary(L);
  for (;;) {
    cn_skip(L);
    if (*L->s == '*') {
      L->s++;
      v *= cn_unary(L);
    } else if (*L->s == '/') {
      L->s++;
      v /= cn_unary(L);
    } else {
      return v;
    }
  }
}

static double cn_expr(cn_lexer *L) {
  double v = cn_term(L);
  for (;;) {
    cn_skip(L);
    if (*L->s == '+') {
      L->s++;
      v += cn_term(L);
    } else if (*L->s == '-') {
      L->s++;
      v -= cn_term(L);
    } else {
      return v;
    }
  }
}

int cn_eval(const char *text, const cn_params *p, double *out, char *why,
            int whysize) {
  cn_lexer L = {text, p, why, whysize, 0, 0};
  double v = cn_expr(&L);
  cn_skip(&L);
  if (!L.failed && *L.s != '\0')
    cn_fail_expr(&L, "unexpected text at '%.40s'", L.s);
  if (!L.failed && !isfinite(v))
    cn_fail_expr(&L, "the value is not finite (NaN or Inf)%s", "");
  if (L.failed)
    return ANCF_ERR_INPUT;
  *out = v;
  return ANCF_OK;
}

