# The paper's comparison: the five seed hinges of Valentini & Pennestri,
# "Elasto-kinematic comparison of flexure hinges undergoing large
# displacement" (Mech. Mach. Theory 110, 2017), with the paper's settings:
# 6 control points of degree 3, the body-2 rotation driven from 0 to 90 deg
# by a linear ramp in 10 s. This coarse model is the paper's, not a
# converged one; see converged.yaml for that.
#
# Each hinge runs twice: quasi-statically (the equilibrium path, exact path
# derivatives) and, as the paper did, dynamically: the 10 s ramp started from
# rest (the drive velocity jumps at t = 0), body 2 a 100 x 100 mm block of
# the same material, generalized-alpha with rho_inf = 0.8. Dynamic runs have
# no stiffness (a quasi-static quantity) and their invariants come from
# velocities and accelerations; comparing the two shows how much of the
# paper's curves is dynamics.
flexzoo: 1

defaults:
  material: {E: 20000, nu: 0.45, density: 1.2e-9}  # MPa, -, t/mm^3
  section: {depth: 1}                               # mm
  discretization: {control_points: 6, degree: 3, quadrature: 4, knots: uniform}
  drive: {from: 0, to: 90, duration: 10, profile: ramp}  # deg, deg, s
  solver: {kind: static, tolerance: 1e-10}
  model: {notch: beam, junctions: rigid, section: plane_stress}  # the paper's
  output:
    every: 1                                        # deg
    quantities: [torque, stiffness, fixed_centrode, moving_centrode,
                 icr_distance, inflection]
    formats: [csv, json]
    plots: [svg]                                    # PNG too: [svg, png]
    report: true                                    # index.html

cases:
  - name: circular
    hinge: {plugin: circular}
  - name: elliptical
    hinge: {plugin: elliptical}
  - name: leaf
    hinge: {plugin: leaf}
  - name: solid-cross
    hinge: {plugin: solid-cross}
  - name: two-flexure-cross
    hinge: {plugin: two-flexure-cross}

  # The same hinges, dynamically.
  - name: circular-dynamic
    hinge: {plugin: circular}
    solver: {kind: dynamic}
    output: {quantities: [torque, fixed_centrode, moving_centrode,
                          icr_distance, inflection]}
  - name: elliptical-dynamic
    hinge: {plugin: elliptical}
    solver: {kind: dynamic}
    output: {quantities: [torque, fixed_centrode, moving_centrode,
                          icr_distance, inflection]}
  - name: leaf-dynamic
    hinge: {plugin: leaf}
    solver: {kind: dynamic}
    output: {quantities: [torque, fixed_centrode, moving_centrode,
                          icr_distance, inflection]}
  - name: solid-cross-dynamic
    hinge: {plugin: solid-cross}
    solver: {kind: dynamic}
    output: {quantities: [torque, fixed_centrode, moving_centrode,
                          icr_distance, inflection]}
  - name: two-flexure-cross-dynamic
    hinge: {plugin: two-flexure-cross}
    solver: {kind: dynamic}
    output: {quantities: [torque, fixed_centrode, moving_centrode,
                          icr_distance, inflection]}
