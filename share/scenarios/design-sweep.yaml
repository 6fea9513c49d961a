# Design example: a parameter study. Which neck of a circular notch hinge
# gives a stiffness of 1000 N mm/rad and turns 2 degrees within the allowable stress?
#
# The notch of design-notch.yaml (10 mm gap, 7075-T6 aluminium, a 1.5 safety
# factor against yield), its neck tmin from 0.2 to 1 mm, in plates 5 and
# 10 mm thick: 34 variants, each converged to 1e-6 (the default accuracy)
# and solved in a few milliseconds. One row per variant in
# DIR/neck/summary.csv: the small-angle stiffness is stiffness@start, the
# largest stress on the way to 5 degrees stress_max_MPa@max, and
# allowable_rotation_deg the rotation where the stress reaches 503 / 1.5 =
# 335 MPa (empty: not within the 5 degrees). The figure
# plots/neck-sweep.svg draws each of them against tmin, one curve per depth.
#
# Read it with README "Parameter studies". Run:
#   flexzoo run share/scenarios/design-sweep.yaml -o sweep
flexzoo: 1

cases:
  - name: neck
    hinge: {plugin: circular, params: {gap: 10}}
    material:
      E: 71700                # MPa (7075-T6)
      nu: 0.33
      yield_strength: 503     # MPa
      safety_factor: 1.5      # allowable stress 335 MPa
    drive: {to: 5}            # deg
    output:
      every: 0.5              # deg
      quantities: [torque, stiffness, stress]
    sweep:
      vary:
        hinge.params.tmin: {from: 0.2, to: 1, steps: 17}  # mm
        section.depth: {values: [5, 10]}                  # mm
