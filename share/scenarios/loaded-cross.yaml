# Loaded-hinge example: a cross-spring pivot carrying a payload, and how
# stiff it stays against the forces it should not yield to.
#
# The paper's two-flexure cross (two 2 mm leaves crossing at the ideal
# pivot (100, 0); E = 20 GPa, 1 mm deep) turned through 30 deg, three ways:
# unloaded; carrying a 2 N payload (a dead force downwards) hung on body 2
# at its edge, 50 mm from the pivot; and the same payload hung at the
# pivot itself (a bracket on body 2 reaching back to (100, 0)). The loads
# are applied at 0 deg, then held while the drive turns body 2.
#
# The quantity support_stiffness is body 2's tangent stiffness at its
# reference point (150, 0): how much force it takes to move it in x or y
# with the rotation held, and in the weakest direction. The figure
# plots/fig-support draws it against the angle: unloaded it falls from 141
# to 1.4 N/mm over the 30 deg, with the payload to 0.21 N/mm (the same
# wherever the payload hangs: with the rotation held, only the force
# counts). The drive's own stiffness is another matter: at 0 deg the
# payload halves it (23.6 to 12.2 N mm/rad: it compresses one leaf); hung
# at the edge its moment makes it negative from 25 deg on (without the
# drive the payload would tip body 2 over), hung at the pivot it stiffens
# the hinge beyond the unloaded one from 10 deg on (47 N mm/rad at 30 deg).
# A payload of 4.65 N at the edge buckles the compressed leaf before the
# drive starts: flexzoo says so and names the load factor.
#
# Run: flexzoo run share/scenarios/loaded-cross.yaml -o loaded
flexzoo: 1

defaults:
  material: {E: 20000, nu: 0.45, density: 1.2e-9}   # MPa, -, t/mm^3
  section: {depth: 1}                                # mm
  # Converged for the cross (share/scenarios/converged.yaml).
  discretization: {control_points: 20, degree: 5, quadrature: 4, knots: graded}
  drive: {from: 0, to: 30}                           # deg
  solver: {kind: static, tolerance: 1e-10}
  output:
    every: 1                                         # deg
    quantities: [torque, stiffness, icr_distance, support_stiffness]
    formats: [csv, json]
    plots: true

cases:
  - name: unloaded
    hinge: {plugin: two-flexure-cross}
  - name: payload-at-edge
    hinge: {plugin: two-flexure-cross}
    loads:
      - force: [0, -2]           # N, a dead load (frame: fixed)
        at: [150, 0]             # mm, body 2's edge (its reference point)
  - name: payload-at-pivot
    hinge: {plugin: two-flexure-cross}
    loads:
      - force: [0, -2]
        at: [100, 0]             # mm, on a bracket of body 2 at the pivot
