/* expr.h - numbers written as expressions over the case's `parameters:`
 * block: + - * / ^, parentheses, pi, sqrt sin cos tan asin acos atan exp
 * log abs, e.g. `side: 0.022*pi*R`. Every result must be finite. Knows
 * nothing of YAML (the tree's numbers, yaml_tree.h, come through here). */
#ifndef ANCF_EXPR_H
#define ANCF_EXPR_H

#include "engine/base/strindex.h"

/* Named parameters for expressions. */
typedef struct cn_params {
  int n, cap;
  char **names;
  double *values;
  ancf_strindex index;  /* names -> position                            */
} cn_params;
void cn_params_free(cn_params *p);
int cn_params_set(cn_params *p, const char *name, double v);

/* Evaluates an expression string; the reason of a failure (without a
 * position) goes to why[whysize]. */
int cn_eval(const char *text, const cn_params *p, double *out, char *why,
            int whysize);

#endif
