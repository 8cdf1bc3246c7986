/* sim_report.c - the force elements and contact pairs of a stepping run
 * (include/ancf/ancf.h: ancf_sim_get_force_element, ancf_sim_get_contact):
 * the values summary.json and the probes report, at the current state. */
#include <stdio.h>
#include <string.h>

#include "engine/api/sim_internal.h"
#include "engine/core/contact/contact.h"
#include "engine/output/probe.h"

/* ANCF_OK if i is in [0, n), else the failure recorded. */
static int report_index(const ancf_sim *sim, const char *fn, int i, int n,
                        const char *what) {
  if (i >= 0 && i < n)
    return ANCF_OK;
  char msg[256];
  snprintf(msg, sizeof msg,
           "%s: %d is not one of the case's %d %s (0 .. ancf_sim_size - 1)", fn,
           i, n, what);
  return ancf_sim_record_error(sim, ANCF_ERR_INPUT, msg);
}

const char *ancf_sim_force_element_name(const ancf_sim *sim, int i) {
  if (!sim || i < 0 || i >= sim->c->scene->nforces)
    return NULL;
  return sim->c->scene->forces[i].name;
}

int ancf_sim_get_force_element(const ancf_sim *sim, int i,
                               ancf_force_element_info *out) {
  const char *fn = "ancf_sim_get_force_element";
  ANCF_CALL(ancf_sim_check_state(sim, fn, out));
  ANCF_CALL(report_index(sim, fn, i, sim->c->scene->nforces, "force elements"));
  ancf_force_report r;
  int statics = !(sim->c->solver->flags & ANCF_SOLVER_DYNAMIC);
  if (ancf_probe_force_element(sim->c, i, sim->q, statics ? NULL : sim->v,
                               sim->t, statics, sim->probe_scratch, &r) != 0)
    return ancf_sim_record_error(sim, ANCF_ERR_SOLVE,
                                 "ancf_sim_get_force_element: the element "
                                 "cannot be evaluated at this state");
  out->force = r.force, out->elongation = r.elongation, out->rate = r.rate;
  out->power = r.power, out->energy = r.energy;
  return ANCF_OK;
}

const char *ancf_sim_contact_name(const ancf_sim *sim, int i) {
  if (!sim || i < 0 || i >= sim->c->scene->ncontacts)
    return NULL;
  return sim->c->scene->contacts[i].name;
}

int ancf_sim_get_contact(const ancf_sim *sim, int i, ancf_contact_info *out) {
  const char *fn = "ancf_sim_get_contact";
  ANCF_CALL(ancf_sim_check_state(sim, fn, out));
  const ancf_scene *m = sim->c->scene;
  ANCF_CALL(report_index(sim, fn, i, m->ncontacts, "contacts"));
  int statics = !(sim->c->solver->flags & ANCF_SOLVER_DYNAMIC);
  ancf_contact_totals T;
  ancf_contact_pair_totals(m, i, sim->q, statics ? NULL : sim->v, &T);
  out->active_points = T.active_points;
  out->penetration = T.max_penetration;
  memcpy(out->normal_force, T.normal, sizeof T.normal);
  memcpy(out->friction_force, T.tangential, sizeof T.tangential);
  out->energy = T.energy;
  out->dissipated = m->contacts[i].dissipated;
  return ANCF_OK;
}

int ancf_sim_get_probe(const ancf_sim *sim, int i, double out[6]) {
  const char *fn = "ancf_sim_get_probe";
  ANCF_CALL(ancf_sim_check_state(sim, fn, out));
  ANCF_CALL(report_index(sim, fn, i, sim->c->nprobes, "probes"));
  for (int k = 0; k < 6; k++)
    out[k] = 0.0;
  ancf_probe_values(sim->c, i, sim->q, sim->v, sim->lambda, sim->t,
                    sim->probe_scratch, out);
  return ANCF_OK;
}

int ancf_sim_get_energies(const ancf_sim *sim, ancf_energies *out) {
  ANCF_CALL(ancf_sim_check_state(sim, "ancf_sim_get_energies", out));
  if (!sim->have_mon) {
    char dynamic[256], msg[512];
    ancf_solver_list_with(ANCF_SOLVER_DYNAMIC, dynamic, sizeof dynamic);
    snprintf(msg, sizeof msg,
             "ancf_sim_get_energies: the case's solver (%s) is a static "
             "one; energies and constraint monitors are computed in "
             "dynamic runs only (solver.type: one of %s)",
             sim->c->solver->name, dynamic);
    return ancf_sim_record_error(sim, ANCF_ERR_INPUT, msg);
  }
  out->kinetic = sim->mon.kinetic;
  out->strain = sim->mon.strain;
  out->gravity = sim->mon.gravity;
  out->total = sim->mon.total;
  out->constraint_position = sim->mon.position;
  out->constraint_velocity = sim->mon.velocity;
  return ANCF_OK;
}
