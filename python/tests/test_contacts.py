"""Contact pairs and force elements from Python (Simulation.contacts,
Simulation.force_elements; ancf_sim_get_contact / ancf_sim_get_force_element
of include/ancf/ancf.h) against closed forms."""
import math

import ancf
from conftest import case_path

INCLINE = case_path("cases", "contact", "incline_slide.yaml")
SPRING = case_path("cases", "mechanisms", "spring_mass_damper.yaml")


# The rod sliding down the incline (alpha = 30 deg, mu = 0.3) after its
# bounce has settled: the normal force balances the weight's normal part,
# m g cos(alpha), and sliding friction is mu times it, opposing the motion
# (along -x); 1e-6 relative (the rod's residual bounce, damped by the
# contact damper to far below that by 0.3 s). The friction has done work.
def test_contact_forces_of_a_sliding_rod():
    m = 7850 * math.pi * 0.01 ** 2 / 4 * 0.1
    normal = m * 9.81 * math.cos(math.radians(30))
    with ancf.Simulation(INCLINE) as sim:
        sim.advance(0.3)
        c = sim.contacts["ground"]
    assert c["active_points"] == 8  # 2 elements, 4 points each
    assert abs(c["normal_force"][2] / normal - 1) < 1e-6
    assert abs(c["friction_force"][0] / (-0.3 * normal) - 1) < 1e-6
    assert c["dissipated"] > 0 and c["penetration"] > 0


# The spring-damper's reported force is its law, k (elongation) + c (rate),
# at any state (k = 100 N/m, c = 0.4 N s/m, no actuator); the power is
# minus force times rate.
def test_force_element_report():
    with ancf.Simulation(SPRING) as sim:
        sim.advance(0.37)
        f = sim.force_elements["spring"]
    law = 100.0 * f["elongation"] + 0.4 * f["rate"]
    assert abs(f["force"] - law) < 1e-12 * max(1.0, abs(law))
    assert abs(f["power"] + f["force"] * f["rate"]) < 1e-12
    assert abs(f["energy"] - 50.0 * f["elongation"] ** 2) < 1e-12
