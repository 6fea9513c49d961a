# flexzoo reference scenario (schema version 1): every key, its unit and its
# built-in default. Check a scenario with `flexzoo check FILE.yaml`; run it
# with `flexzoo run FILE.yaml -o DIR`.
#
# Rules that hold everywhere:
# - Unknown keys are errors, and so are duplicate keys (typos are never
#   silently ignored). Every error names FILE:LINE:COLUMN.
# - Numbers are written plain (20000, 0.45, 1.2e-9); a quoted "20000" is a
#   string, not a number. NaN, .inf and numbers that overflow are refused.
# - Booleans are plain true or false.
# - Aliases (*ref), anchors used as templates and YAML tags are not
#   supported: use `defaults:` instead.
# - Angles at the user interface are in degrees; lengths in mm, forces in N,
#   stresses in MPa, masses in t (so that density is in t/mm^3).

# Schema version (required). Must be the integer 1.
flexzoo: 1

# Optional. Merged into every case: a case's own keys win, key by key inside
# each section (defaults drive {from: 0, to: 90} with a case's drive
# {from: 10} gives 10 -> 90). Any key left out everywhere takes the built-in
# default shown in the comment.
defaults:
  material:
    E: 20000          # Young's modulus, MPa, > 0 (default 20000)
    nu: 0.45          # Poisson's ratio, -, in (-1, 0.5) (default 0.45; recorded only)
    density: 1.2e-9   # t/mm^3, > 0 (default 1.2e-9; used in dynamic mode)
    # yield_strength: 300  # MPa, > 0 (default: none). With it, CASE.json has
                      # allowable_rotation_deg: the first rotation where the
                      # largest surface stress reaches yield_strength /
                      # safety_factor, located on the path to the solver's
                      # tolerance (static solver), or null and the largest
                      # stress ratio stress_ratio_max; stress beyond it is
                      # warned about
    safety_factor: 1  # >= 1, <= 1e6: the allowable stress is yield_strength
                      # divided by it (default 1)
  section:
    depth: 1          # out-of-plane thickness of the beams, mm, > 0 (default 1)
  discretization:
    accuracy: 1e-6    # 1e-12..1e-2: flexzoo chooses the control points per beam
                      # (11, 21, 41, ... by doubling, at most 4096) until the
                      # estimated error of the torque (relative to its largest
                      # magnitude on the path) and of body 2's reference point
                      # (relative to the hinge's size) is below it; CASE.json:
                      # error_estimate; a warning when it is not reached
                      # (default 1e-6 when control_points is not given; not
                      # together with control_points)
    # control_points: 6  # fixed B-spline control points per beam, > degree,
                      # <= 10000, instead of accuracy (the paper's: 6, with
                      # degree 3, quadrature 4, knots uniform, which are then
                      # the defaults of the three keys below)
    degree: 5         # B-spline degree, 2..10 (default 5 with accuracy, 3 with
                      # control_points)
    quadrature: 6     # Gauss points per knot span, 1..20 (default degree + 1
                      # with accuracy, 4 with control_points)
    knots: graded     # uniform (paper) | graded: by the thickness law, with
                      # the breakpoints its plugin declares (default graded
                      # with accuracy, uniform with control_points)
    estimate: false   # with control_points: estimate their error from runs
                      # at 2x and 4x the control points, CASE.json
                      # error_estimate (default false)
    membrane_quadrature: 0  # Gauss points per span for the axial-strain term,
                      # 0..20; 0: the same rule as the rest (default 0). A
                      # smaller rule (degree - 1 points) removes membrane
                      # locking of coarse models of thin beams
  drive:
    from: 0           # initial body-2 angle, deg, |from| <= 3600 (default 0)
    to: 90            # final body-2 angle, deg, |to| <= 3600, != from (default 90)
    duration: 10      # s, > 0; time of the whole drive in dynamic mode (default 10)
    profile: ramp     # ramp (constant rate) | smooth (zero rate at the ends) (default ramp)
    kind: rotation    # rotation: body 2's angle prescribed, translation free (the
                      # paper); loads are applied at `from` first (continuation in
                      # a load factor, not output rows), then held | load: no
                      # drive, body 2 free in x, y, theta; the loads are scaled by
                      # a load factor walking from `from` to `to` (every and
                      # solver.max_step in its units); CSV: load_factor, then
                      # theta_deg (body 2's rotation, a result); torque and
                      # stiffness do not exist (refused; left out of the default
                      # quantities); centrodes and the inflection circle by the
                      # chain rule through dtheta/dload, rows where body 2 does
                      # not turn left out (quasi-static solver only)
                      # (default rotation)
  solver:
    # Every quasi-static path watches the KKT determinant's sign: where it
    # changes (a critical point: a bifurcation, buckling, or a limit point)
    # the path stops before it, the point located to the tolerance and
    # reported on standard error and in CASE.json critical_points
    # [{kind, load_factor, theta_deg}]; the rows before it are kept (exit 0).
    # Two critical points within one path step leave the sign as it was:
    # solver.max_step bounds the step.
    kind: static      # static (quasi-static path following) | dynamic (default static)
    continuation: parameter  # parameter: steps in the drive angle or load
                      # factor, the path stops at a critical point | arclength:
                      # past limit points by pseudo-arclength steps (rows where
                      # the parameter crosses the output grid, in either
                      # direction), bifurcations reported while the path stays
                      # on its branch (default parameter)
    tolerance: 1e-10  # relative Newton tolerance, in (0, 1e-2] (default 1e-10)
    max_iterations: 25  # Newton iterations per step, 1..1000 (default 25)
    max_step: 5       # static: largest path step, deg, > 0 (default 5)
    # time_step: 0.01 # dynamic: time step, s, > 0 (default duration / 1000);
                      # halved automatically where Newton fails
    rho_inf: 0.8      # dynamic: generalized-alpha spectral radius at infinite
                      # frequency, [0, 1]: 1 no numerical damping (unstable
                      # with constraints), 0 most (default 0.8)
  output:
    every: 1          # deg between output rows, > 0 (default 1)
    # Non-empty list of: torque, stiffness, fixed_centrode, moving_centrode,
    # icr_distance, inflection, reference_point, frequencies, stress, shape,
    # support_stiffness.
    # Default: the first six. Only what is asked for is computed: torque
    # alone needs no path derivatives, the centrodes, icr_distance and
    # stiffness first-order ones, inflection second-order ones; frequencies
    # (the three lowest natural frequencies, Hz, columns f1_Hz..f3_Hz) need
    # the mass matrix. The dynamic solver has no stiffness and no
    # frequencies (both belong to quasi-static equilibria) and adds a
    # time_s column. stress: the largest surface stress |E (eps +- kappa t/2)|
    # over every beam, maximised along it (columns stress_max_MPa,
    # strain_max, stress_beam, stress_s0_mm: the beam and the reference arc
    # length where it is); no path derivatives. shape: the deformed hinge in
    # <outdir>/CASE-shape.csv (theta_deg, beam, s0_mm, x_mm, y_mm,
    # thickness_mm, stress_top_MPa, stress_bottom_MPa and the surfaces'
    # points xtop_mm .. ybottom_mm; "top" is the left of the beam's
    # direction; rows beam = body1, body2 give each body's edge) and the
    # figure plots/fig-shape. support_stiffness: body 2's tangent stiffness
    # at its reference point in the fixed frame, the beams in equilibrium,
    # the loads' geometric stiffness included (static solver): rows force x,
    # force y, moment; columns x, y, theta: kxx_N_per_mm, kxy_N_per_mm,
    # kxt_N_per_rad, kyx_N_per_mm, kyy_N_per_mm, kyt_N_per_rad, ktx_N,
    # kty_N, ktt_Nmm_per_rad, and support_min_N_per_mm (the smallest
    # eigenvalue of the symmetric translational block: the weakest bearing
    # direction with the rotation held); not symmetric under a follower load
    # (CASE.json support_stiffness.symmetric); figure plots/fig-support.
    # frequencies include the loads' stiffness (not with a follower: its
    # eigenproblem is not symmetric); an unstable state is warned about and
    # its diverging mode reported at 0 Hz.
    quantities: [torque, stiffness, fixed_centrode, moving_centrode,
                 icr_distance, inflection]
    formats: [csv]    # non-empty list of: csv, json (default [csv]); CASE.json
                      # with the settings, the cost and the solver's record
                      # is always written, with the rows too when json is listed
    stop_at_yield: false  # true: the path ends at the allowable rotation
                      # (needs material.yield_strength) (default false)
    shape_points: 41  # points per beam in CASE-shape.csv, 2..10000 (default 41)
    shape_every: 15   # deg between the shapes, a multiple of every, > 0; the
                      # last angle (and a stop at yield) always has one
                      # (default 15)
    plots: true       # true | false | [svg] | [svg, png]: write gnuplot
                      # scripts of the paper's figures to <outdir>/plots and
                      # draw them, if gnuplot was found at configure time:
                      # true is SVG and PNG, [svg] the SVG only (the PNG
                      # costs more than the SVG); dynamic runs get figures of
                      # their own, STEM-dynamic; a case with a sweep gets
                      # plots/NAME-sweep (default true)
    variants: false   # a case with a sweep: also each variant's rows, in
                      # <outdir>/NAME/00042.csv (CASE.csv's columns), one per
                      # variant (default false: NAME/summary.csv only)
    report: false     # true: the case is in <outdir>/index.html, the run's
                      # self-contained report (key figures, an animation of
                      # the hinge, every figure; a study: its summary); it
                      # computes the shapes for the animation (every 2 deg,
                      # 21 points, unless shape_every, shape_points say)
                      # (default false)
  body2:              # the driven body, for the dynamic mode and frequencies:
                      # a block of the material centred on the body-2 frame
                      # origin (the paper's body 2: x from 150 to 250 mm)
    width: 100        # mm, >= 0 (default 100)
    height: 100       # mm, >= 0 (default 100)
    # mass: 1.2e-5    # t, >= 0; overrides density * width * height * depth
    # inertia: 2.4e-2 # t mm^2 about the frame origin, >= 0; overrides
                      # mass (width^2 + height^2) / 12
  model:              # how the beams stand for the real, one-piece hinge
    notch: elasticity # beam: the thickness law alone (the paper) | elasticity:
                      # where the thickness varies, EI corrected to 2-D
                      # elasticity from the law's slope and curvature (notches
                      # and fillets: within 1 % of plane-stress FE for t/rho
                      # up to 0.5, warned beyond; the beam model is 0.4 t/rho
                      # too stiff) (default elasticity)
    junctions: elastic # rigid: beams clamped in rigid bodies (the paper) |
                      # elastic: the bodies are of the beams' material, each
                      # clamped end turns at its root as if 0.42 t longer
                      # (2-D FE of leaves in blocks: within 0.5 % for t/L up
                      # to 0.25, where rigid clamps are 2-22 % too stiff)
                      # (default elastic)
    section: auto     # plane_stress: E (a thin part, the paper) |
                      # plane_strain: E / (1 - nu^2) (a part much deeper
                      # than sqrt(rho t)) | auto: E / (1 - nu^2 phi), phi
                      # from the depth over the compliant length (a neck's
                      # rho^0.4 t^0.6, else a quarter of the beam; 3-D FE:
                      # within 1 %) (default auto)
  # The defaults are the real part's model (DESIGN.md 6.5); the paper's beam
  # model is {notch: beam, junctions: rigid, section: plane_stress}.

  # Constant loads on body 2 (default: none), a list; a case's list replaces
  # the defaults' whole. Each is a force or a moment:
  #   - force: [0, -10]   # N, [Fx, Fy]
  #     at: [150, 0]      # mm, the body-2 point it acts on, in the reference
  #                       # configuration (default: the body-2 reference point)
  #     frame: fixed      # fixed: a dead load, constant direction | body: a
  #                       # follower, turning with body 2 (default fixed)
  #   - moment: 50        # N mm, counter-clockwise positive
  # Loads need the quasi-static solver. A preload that buckles the hinge
  # before the drive starts is an error naming the load factor.
  loads: []

# Required, non-empty. One entry per simulation.
cases:
  - name: leaf        # required; the output file stem (<outdir>/leaf.csv):
                      # letters, digits, '.', '_', '-', not starting with '.',
                      # at most 63 characters, unique in the file
    description: >-   # optional free text, ignored
      The paper's leaf hinge, constant thickness 2 mm.
    hinge:
      plugin: leaf    # required; a plugin name from `flexzoo list`
      params: {}      # optional; KEY: number, at most 32, see `flexzoo describe leaf`;
                      # omitted keys take the plugin's defaults (the paper's data)
    # Any section of `defaults:` may be repeated here, key by key, e.g.:
    drive: {to: 90}

  # A parameter study: the case's variants, one per combination of values
  # (DESIGN.md 6.4). A variant is the case with the varied keys written in:
  # merged and validated like any case, so a combination the case cannot take
  # (3 control points of degree 3, a plugin's own rule, a Newton failure, a
  # path that buckles) is that variant's row with status failed and the
  # reason; the others go on and the exit status is 1. Output:
  # <outdir>/NAME/summary.csv, one row per variant in variant order (0, 1,
  # ...): variant, status (ok | failed | pending: not solved yet, after an
  # interrupt), the varied keys' values, then for every column of the case's
  # CSV (the path's coordinate theta_deg aside) Q@start, Q@end, Q@min, Q@max
  # (a beam label column: at start and end only), allowable_rotation_deg
  # (with a yield strength; empty when not reached), control_points (per
  # beam, the chosen ones with accuracy), error_estimate (with accuracy or
  # estimate), message (the warnings of an ok variant, the reason of a failed
  # one; quoted when it holds a comma). Its bytes do not depend on -j, on
  # --shard and merge, or on MPI ranks. No NAME.csv is written for it.
  - name: neck
    hinge: {plugin: circular}
    material: {E: 70000, yield_strength: 280}
    output: {quantities: [torque, stiffness, stress]}
    sweep:
      mode: grid      # grid: every combination, the first key slowest |
                      # zip: the lists in lockstep (one length) | random:
                      # samples uniform in the ranges (default grid)
      # samples: 1000 # random only: the variants, 1..1e9 (required there)
      # seed: 1       # random only: 0..2^53 (default 1); the samples depend on
                      # the seed and the variant only (any thread, shard, rank)
      vary:           # required, 1..8 keys: any scalar key of the case by its
                      # dotted path: hinge.params.NAME, material.E,
                      # section.depth, discretization.control_points,
                      # drive.to, solver.tolerance, body2.mass, output.every,
                      # loads[N].moment, loads[N].force[0] (or [1]),
                      # loads[N].at[0] (or [1]), loads[N].frame (N from 1, a
                      # load the case's own list has); not drive.kind (it
                      # changes the columns), lists, name or hinge.plugin
        hinge.params.tmin: {from: 0.5, to: 3, steps: 11}  # linear, steps >= 2
        section.depth: {from: 1, to: 100, steps: 3, scale: log}  # geometric:
                      # from and to of one sign, not 0
        discretization.knots: {values: [uniform, graded]}  # as written: numbers
                      # or words; each value is checked as its key checks it
                      # (a plugin parameter against its range), an integer
                      # key's range must give integers (random rounds them)
