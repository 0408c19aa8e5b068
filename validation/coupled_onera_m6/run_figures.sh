#!/bin/bash
# The runs of the paper's figures (seed 000: Figs. 14-15 first-bending / first-torsion initial
# velocity, Figs. 21-22 small 0.1x / large 1x initial velocity) on the coarse case
# input/coupled_m6_coarse.cfg at h/c_r = 0.018 and the fitted rho_inf, the three structures side
# by side; then plot_figures.py draws one PNG per figure.
#   validation/coupled_onera_m6/run_figures.sh OUT RHO T_END OMEGA_TAU [FIGURE ...]
# FIGURE: fig14 (mode 1, 1 m/s), fig15 (torsion mode TORSION_MODE, default 2: README.md,
#         "Session 10", the mode shapes), fig21 (mode 1, 0.1 m/s), fig22 (mode 1, 1 m/s: the
#         runs of fig14, the same initial condition; the paper's Fig. 22 is Fig. 14's case with
#         the von Karman model beside it); default all.
# At most JOBS (default 2) runs at a time, one thread each, normal priority (the machine is
# shared). A run already finished in OUT (summary.json present) is not run again. DELA (default
# build/bin/dela) is the executable.
set -e
out=$1 rho=$2 t_end=$3 omega=$4; shift 4
figs=${*:-fig14 fig15 fig21 fig22}
torsion=${TORSION_MODE:-2}
jobs=${JOBS:-2}
root=$(cd "$(dirname "$0")/../.." && pwd)
dela=${DELA:-$root/build/bin/dela}
export OMP_WAIT_POLICY=passive
dir_of() { if [ "$1" = fig22 ]; then echo fig14; else echo "$1"; fi; }
ic_of() {
  case $1 in
    fig14|fig22) echo "--plate_fe.initial_mode=1 --plate_fe.initial_velocity=1.0" ;;
    fig15) echo "--plate_fe.initial_mode=$torsion --plate_fe.initial_velocity=1.0" ;;
    fig21) echo "--plate_fe.initial_mode=1 --plate_fe.initial_velocity=0.1" ;;
    *) echo "unknown figure $1" >&2; exit 1 ;;
  esac
}
jobfile=$(mktemp)
trap 'rm -f "$jobfile"' EXIT
for f in $figs; do
  ic=$(ic_of "$f")
  d=$out/$(dir_of "$f")
  mkdir -p "$d"
  for s in linear corotational von-karman-global; do
    [ -f "$d/$s/summary.json" ] && continue
    echo "$dela run $root/input/coupled_m6_coarse.cfg --output $d/$s --quiet --no-plots" \
      "--coupled.rho_inf=$rho --coupled_wing.h_over_cr=0.018 --run.t_end=$t_end" \
      "--plate_fe.structure=$s $ic > $d/$s.log 2>&1 || echo exit \$? $d/$s.log"
  done
done | sort -u > "$jobfile"
xargs -P "$jobs" -I CMD bash -c CMD < "$jobfile"
for f in $figs; do
  /usr/bin/python3 "$(dirname "$0")/plot_figures.py" "$out/$(dir_of "$f")" "$f" "$omega" \
    "$f: h/c_r = 0.018, rho_inf = $rho" "$out/$f.png"
done
