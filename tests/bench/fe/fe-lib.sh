# Shared by run-fe.sh and run-fe-zoo.sh (sourced; $out the results
# directory, $FLEXZOO the program).

# flexzoo's runs: case_entry NAME PLUGIN PARAMS MODEL writes one case;
# scene_run DEPTH TO EVERY QUANTITIES runs the cases on its standard input
# (E 20000 MPa, nu 0.3, accuracy 1e-8, from 0 deg) into $out/fe/run.
case_entry() {
  echo "  - {name: $1, hinge: {plugin: $2, params: {$3}},"
  echo "     model: {$4}}"
}
scene_run() {
  {
    echo "flexzoo: 1"
    echo "defaults:"
    echo "  material: {E: 20000, nu: 0.3}"
    echo "  section: {depth: $1}"
    echo "  discretization: {accuracy: 1e-8}"
    echo "  drive: {from: 0, to: $2}"
    echo "  output: {every: $3, quantities: [$4]}"
    echo "cases:"
    cat
  } >"$out/fe/scene.yaml"
  "$FLEXZOO" run -q --clean "$out/fe/scene.yaml" -o "$out/fe/run" >/dev/null
}
PAPER="notch: beam, junctions: rigid, section: plane_stress"
# hinge2d's k_fe from its line on the standard input
kfe() { awk '{ for (i = 1; i < NF; ++i) if ($i == "k_fe") print $(i + 1) }'; }

# k_pair PLUGIN PARAMS: flexzoo's paper model and its elastic junctions,
# "k_paper k_elastic"
k_pair() {
  {
    case_entry paper $1 "$2" "$PAPER"
    case_entry real $1 "$2" \
      "notch: beam, junctions: elastic, section: plane_stress"
  } | scene_run 1 0.01 0.01 stiffness || exit 1
  echo "$(sed -n 2p "$out/fe/run/paper.csv" | cut -d, -f2)" \
    "$(sed -n 2p "$out/fe/run/real.csv" | cut -d, -f2)"
}
