/* case_limits.c - the limits: block (docs/case-format.md, "Limits"):
 *   - a set-up estimate of the memory a run needs, checked against
 *     limits.max_memory (default: a fraction of the physical memory)
 *     before the element data and the solver's matrices are allocated, so
 *     that a mesh too large for the machine is refused in a second instead
 *     of failing after minutes of allocation and paging;
 *   - sanity checks of thin bodies: a shell's thickness or a beam's section
 *     depth against its radius of curvature, its span and its elements.
 *
 * The estimate (bytes) is
 *   32 MiB + sum over elements and force elements of
 *            (reference data + ndof^2 * b_e * w) + ncoord * b_c,
 * w = max(1, log2(n_s) / 10) for the n_s surface elements (kind SURFACE,
 * elements/element.h) and the edge couplings between them (at 3/4 of an
 * entry), 1 for the others; checked once before the element data are
 * allocated (elements only) and, if the scene has force elements, again
 * once the whole case is loaded (case.c: the edge couplings need the
 * element data and the boundary conditions to be found; the case's force
 * elements and the contact elements load later),
 * with b_e, b_c the solver's memory_per_entry and memory_per_coordinate
 * (solver.h). They were calibrated against the peak resident memory of
 * runs from 20 MB to 4 GB (docs/case-format.md gives the table); the
 * estimate lies 1.2 to 2.6 times above them, so a refused case would
 * really not have fitted.
 */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "engine/case/case_loader.h"
#include "engine/solvers/solver.h"

#define LIMITS_BASE_BYTES (32.0 * 1048576.0)

/* Physical memory in bytes, or 0 if the system does not say. */
static double physical_memory(void) {
  long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
  return pages > 0 && size > 0 ? (double)pages * (double)size : 0.0;
}

/* "8 GiB", "500 MB", "2e9" (bytes): the bytes, or -1 with no unit match. */
static double bytes_with_unit(const char *s) {
  static const struct {
    const char *unit;
    double factor;
  } units[] = {{"B", 1.0},          {"kB", 1e3},          {"MB", 1e6},
               {"GB", 1e9},         {"TB", 1e12},         {"KiB", 1024.0},
               {"MiB", 1048576.0},  {"GiB", 1073741824.0},
               {"TiB", 1099511627776.0}};
  char *end;
  double v = strtod(s, &end);
  if (end == s)
    return -1.0;
  while (isspace((unsigned char)*end))
    end++;
  for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
    if (strcmp(end, units[i].unit) == 0)
      return v * units[i].factor;
  return -1.0;
}

static int read_max_memory(loader *L, cnode *v, double *out) {
  double b = -1.0;
  ANCF_CALL(case_expect_kind(L, v, CN_SCALAR, "limits.max_memory"));
  /* a size with a unit, else a number of bytes or an expression of the
   * parameters (whose own message is replaced: the size's says more) */
  if ((b = bytes_with_unit(v->scalar)) < 0.0 &&
      case_read_number(L, v, &b) != ANCF_OK)
    b = -1.0;
  if (!(b >= 1048576.0 && b <= 1e18))
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: limits.max_memory must be a size from 1 MiB to "
                     "1e18 bytes (a number of bytes, or with a unit: B, kB, "
                     "MB, GB, TB, KiB, MiB, GiB, TiB, e.g. 8 GiB), got '%s'",
                     case_where(L, v), v->scalar);
  *out = b;
  return ANCF_OK;
}

int case_load_limits(loader *L, cnode *n) {
  ancf_limits *lim = &L->c->limits;
  lim->check_geometry = 1;
  lim->max_memory = ANCF_DEFAULT_MEMORY_FRACTION * physical_memory();
  if (!(lim->max_memory > 0.0))
    lim->max_memory = 1e18; /* unknown physical memory: no default limit */
  if (!n)
    return ANCF_OK;
  ANCF_CALL(case_expect_kind(L, n, CN_MAP, "limits"));
  cnode *v;
  if ((v = cn_get(n, "max_memory"))) {
    ANCF_CALL(read_max_memory(L, v, &lim->max_memory));
    lim->max_memory_given = 1;
  }
  if ((v = cn_get(n, "check_geometry"))) {
    ANCF_CALL(case_expect_kind(L, v, CN_SCALAR, "limits.check_geometry"));
    if (strcmp(v->scalar, "true") == 0)
      lim->check_geometry = 1;
    else if (strcmp(v->scalar, "false") == 0)
      lim->check_geometry = 0;
    else
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: limits.check_geometry must be true or false",
                       case_where(L, v));
  }
  return cn_check_unused(n, "limits", "max_memory, check_geometry", L->err);
}

static void human_bytes(double b, char *buf, size_t size) {
  if (b >= 1073741824.0)
    snprintf(buf, size, "%.1f GiB", b / 1073741824.0);
  else
    snprintf(buf, size, "%.0f MiB", b / 1048576.0);
}

int case_check_memory(loader *L) {
  const ancf_scene *m = L->m;
  ancf_limits *lim = &L->c->limits;
  const ancf_solver_type *solver = L->c->solver;
  double data = 0.0, entries = 0.0, surface = 0.0;
  int nsurface = 0;
  for (int k = 0; k < m->nelements; k++) {
    const ancf_element_type *t = m->element_type[k];
    double e = (double)t->ndof * (double)t->ndof;
    data += (double)((t->data_size + 15) / 16 * 16);
    entries += e;
    if (t->kind & ANCF_ELEMENT_SURFACE)
      surface += e, nsurface++;
  }
  /* force elements (none at the first check; at the second, after the
   * whole case: the edge couplings of bending: exact shells, whose 54 x 54
   * blocks join two elements and widen the factors' fill like the surface
   * they lie on, the case's force elements and the contact elements;
   * their own data, 8 kB each, is 2 % of what their blocks cost) */
  int nforce = ancf_scene_nforce_all(m);
  for (int f = 0; f < nforce; f++) {
    const ancf_force_element *F = ancf_scene_force_at(m, f);
    double e = (double)F->ncoord * (double)F->ncoord;
    if (f >= m->nforces + m->ncontact_elements) {
      /* 28 of a coupling's 36 node pairs are its two elements' already,
       * so an entry costs less than an element's: 3/4 of one, from the
       * peaks of the coupled runs in docs/case-format.md */
      e *= 0.75;
      surface += e;
    }
    entries += e;
  }
  /* the LU factors of a surface mesh fill in like n log n (nested
   * dissection), those of a chain of beams like n: surface entries weigh
   * log2(elements)/10 (1 up to 1024 elements) */
  if (nsurface > 1024)
    entries += surface * (log2((double)nsurface) / 10.0 - 1.0);
  double est = LIMITS_BASE_BYTES + data +
               entries * solver->memory_per_entry +
               (double)m->ncoord * solver->memory_per_coordinate;
  lim->memory_estimate = est;
  if (est <= lim->max_memory)
    return ANCF_OK;
  char need[32], have[32];
  human_bytes(est, need, sizeof need);
  human_bytes(lim->max_memory, have, sizeof have);
  char why[160];
  if (lim->max_memory_given)
    snprintf(why, sizeof why, "limits.max_memory");
  else
    snprintf(why, sizeof why,
             "the default limit, %.0f%% of this machine's physical memory",
             100.0 * ANCF_DEFAULT_MEMORY_FRACTION);
  return ancf_fail(
      L->err, ANCF_ERR_INPUT,
      "%s: the %s run of this scene (%d elements, %d coordinates%s) needs "
      "an estimated %s (element data %.0f MiB, matrices and factors of "
      "%.3g element-matrix entries), more than %s allows (%s); %s. Use "
      "fewer elements, or raise limits.max_memory if the machine has the "
      "memory",
      L->path, solver->name, m->nelements, m->ncoord,
      m->ncouplings ? ", with the edge couplings of bending: exact" : "",
      need, data / 1048576.0, entries, have, why,
      nforce ? "no solver matrix was allocated"
             : "nothing was allocated");
}

int case_check_thin(loader *L, const cnode *where, const char *body,
                    const char *what, double t, double R, double span,
                    double edge) {
  if (!L->c->limits.check_geometry)
    return ANCF_OK;
  const char *off = "; set limits.check_geometry: false to run it anyway";
  if (R > 0.0 && t > 0.5 * R)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: body '%s': the %s %g is more than half the radius "
                     "of curvature %g (t/R = %.3g): the thin-body model "
                     "assumes t/R << 1 (its inner face would lie at R - t/2 "
                     "= %g): make it thinner or the radius larger%s",
                     case_where(L, where), body, what, t, R, t / R,
                     R - 0.5 * t, off);
  if (t > span)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: body '%s': the %s %g exceeds the body's span %g: "
                     "that is a block, not a thin body%s",
                     case_where(L, where), body, what, t, span, off);
  if (t > 100.0 * edge)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: body '%s': the %s %g is more than 100 times the "
                     "elements' size %g: a thin-body model cannot resolve "
                     "variations over lengths below its thickness, so the "
                     "finer mesh only costs time: use fewer elements%s",
                     case_where(L, where), body, what, t, edge, off);
  return ANCF_OK;
}
