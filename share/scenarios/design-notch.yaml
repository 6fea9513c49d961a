# Design example: how far can a hinge cut in aluminium turn before it
# yields, and what does it look like there?
#
# Three monolithic hinges of the same 10 mm gap and 0.5 mm thinnest section,
# cut in a 10 mm thick plate of 7075-T6 aluminium (E = 71.7 GPa, yield
# strength 503 MPa), with a safety factor of 1.5 against yield: a circular
# notch (R = 5 mm), a long elliptical notch and a leaf. Each path stops at
# its allowable rotation (stop_at_yield), the designer's real stroke; the
# rotation is located on the path to the solver's tolerance and printed in
# the one-line summary (on a terminal) and in CASE.json
# (allowable_rotation_deg). The figure plots/fig-shape shows each hinge
# every degree and at the stop, its surfaces coloured by stress.
#
# Read it with README "Stress and the allowable rotation". Run:
#   flexzoo run share/scenarios/design-notch.yaml -o design
flexzoo: 1

defaults:
  material:
    E: 71700                # MPa (7075-T6)
    nu: 0.33
    density: 2.81e-9        # t/mm^3
    yield_strength: 503     # MPa
    safety_factor: 1.5      # allowable stress 335 MPa
  section: {depth: 10}      # mm, the plate's thickness
  # Converged (the allowable rotations to 1e-7, tests/exact/t-strength):
  # graded knots put the control points where the section is thin.
  discretization: {control_points: 40, degree: 5, quadrature: 6, knots: graded}
  drive: {from: 0, to: 30}  # deg: more than any of them can take
  solver: {kind: static, tolerance: 1e-10}
  output:
    every: 0.25             # deg
    quantities: [torque, stiffness, fixed_centrode, icr_distance, stress,
                 shape]
    stop_at_yield: true
    shape_every: 1          # deg
    formats: [csv, json]
    plots: true

cases:
  - name: circular-notch    # R = gap/2 = 5 mm: t/R = 0.1
    hinge: {plugin: circular, params: {gap: 10, tmin: 0.5}}
  - name: elliptical-notch  # semi-axes 5 mm along, 2.5 mm across: root
    hinge:                  # radius a^2/b = 10 mm, t/rho = 0.05
      plugin: elliptical
      params: {gap: 10, tmin: 0.5, ratio: 0.5}
    discretization: {control_points: 48, degree: 6, quadrature: 7}
  - name: leaf              # t/L = 0.05
    hinge: {plugin: leaf, params: {gap: 10, thickness: 0.5}}
    discretization: {control_points: 16, quadrature: 4}
