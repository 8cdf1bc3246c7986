# Fuzz seed (tests/fuzz/run.sh): bushings, a diagonal one with damping to
# ground and a full 6 x 6 one between two rigid bodies.
case: seed_bushing
bodies:
  - {name: block, type: rigid_body, mass: 2.0, center_of_mass: [0.1, 0, 0],
     inertia: [0.01, 0.012, 0.015], origin: [0.3, -0.2, 0.5],
     rotation: {axis: [1, 1, 0], angle_deg: 40}}
  - {name: block2, type: rigid_body, mass: 2.0, inertia: [0.01, 0.012, 0.015],
     origin: [1.3, -0.2, 0.5]}
force_elements:
  - {type: bushing, name: mount, at: {body: block, local: [0, 0, 0]},
     to: ground, stiffness: [2e6, 2e6, 3e6, 1e3, 1e3, 2e3],
     damping: [200, 200, 300, 0.1, 0.1, 0.2]}
  - type: bushing
    name: link
    at: {body: block2, local: [-0.5, 0, 0]}
    to: {body: block, local: [0.5, 0, 0]}
    stiffness: [1e6, 1e4, 0, 0, 0, 0,
                1e4, 1e6, 0, 0, 0, 0,
                0, 0, 1e6, 0, 0, 0,
                0, 0, 0, 1e3, 0, 0,
                0, 0, 0, 0, 1e3, 0,
                0, 0, 0, 0, 0, 1e3]
    allow_negative: false
loads:
  - {type: gravity, value: [0, -9.81, 0]}
solver: {type: static, steps: 1}
output: {vtk: false}
probes:
  o: {body: block, local: [0, 0, 0]}
  mount: {kind: force_element, force: mount}
