# The paper's five seed hinges converged, as the real, one-piece parts
# (the default model, DESIGN.md 6.5: notches corrected to 2-D elasticity,
# elastic junctions, the section's depth; paper.yaml keeps the paper's beam
# model), with the discretisation chosen by flexzoo until its error estimate is below
# 1e-9 (torque relative to its largest value, body-2 point relative to the
# hinge's size; flexzoo(1), discretization.accuracy). Each CASE.json says
# what was chosen and the estimate reached (error_estimate). The same
# hinges at fixed, hand-picked settings: converged-fixed.yaml.
flexzoo: 1

defaults:
  material: {E: 20000, nu: 0.45, density: 1.2e-9}  # MPa, -, t/mm^3
  section: {depth: 1}                               # mm
  discretization: {accuracy: 1e-9}
  drive: {from: 0, to: 90, duration: 10, profile: ramp}  # deg, deg, s
  solver: {kind: static, tolerance: 1e-10}
  output:
    every: 1                                        # deg
    quantities: [torque, stiffness, fixed_centrode, moving_centrode,
                 icr_distance, inflection]
    formats: [csv, json]
    plots: true

cases:
  - {name: circular, hinge: {plugin: circular}}
  - {name: elliptical, hinge: {plugin: elliptical}}
  - {name: leaf, hinge: {plugin: leaf}}
  - {name: solid-cross, hinge: {plugin: solid-cross}}
  - {name: two-flexure-cross, hinge: {plugin: two-flexure-cross}}
