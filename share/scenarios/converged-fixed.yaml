# The paper's five seed hinges at fixed settings chosen by hand to be
# converged (README, "Accuracy"), for those who want a discretisation that
# never changes: torque within 1e-8 and the body-2 point within 1e-7 mm of
# the exact pure-moment solution (single-beam hinges) or of a run with twice
# the control points (cross hinges); checked by tests/exact/. converged.yaml
# asks for the accuracy instead and lets flexzoo choose.
flexzoo: 1

defaults:
  # the paper's beam model, whose exact solutions the settings were chosen by
  model: {notch: beam, junctions: rigid, section: plane_stress}
  material: {E: 20000, nu: 0.45, density: 1.2e-9}  # MPa, -, t/mm^3
  section: {depth: 1}                               # mm
  discretization: {degree: 5, quadrature: 6, knots: graded}
  drive: {from: 0, to: 90, duration: 10, profile: ramp}  # deg, deg, s
  solver: {kind: static, tolerance: 1e-10}
  output:
    every: 1                                        # deg
    quantities: [torque, stiffness, fixed_centrode, moving_centrode,
                 icr_distance, inflection]
    formats: [csv, json]
    plots: true

cases:
  - name: circular
    hinge: {plugin: circular}
    discretization: {control_points: 56}
  - name: elliptical
    hinge: {plugin: elliptical}
    discretization: {control_points: 48, degree: 6, quadrature: 7}
  - name: leaf                          # constant thickness: 4 Gauss points suffice
    hinge: {plugin: leaf}
    discretization: {control_points: 16, quadrature: 4}
  - name: solid-cross
    hinge: {plugin: solid-cross}
    discretization: {control_points: 41, quadrature: 4}  # odd: equal halves
  - name: two-flexure-cross
    hinge: {plugin: two-flexure-cross}
    discretization: {control_points: 20, quadrature: 4}
