#!/bin/bash
# Convergence of the growth rate at one point (issue 14: three fluid meshes, three plate meshes,
# three steps): the LINEAR plate at h/c_r = 0.025 and the case's rho_inf = 5.803 (the density fit
# on fluid h = 3, sigma ~ 0), each run 0.2 s of input/coupled_m6_coarse.cfg (fluid h = 3, RK4 at
# 6e-6 s, plate 6 x 12 x 2) with one change; sigma of the dominant oscillating mode of the tip
# LE history after 0.03 s (matrix pencil, order 8, poles with Im s > 0 as in dela neutral-point
# --fit pencil: ../coupled_panel/sweep.py modal_decay). A shift d sigma is a shift of the neutral
# density by d sigma / 15.1 kg/m^3 (d sigma / d rho of the h = 3 fit) or of the neutral thickness
# by d sigma / 1.1e4 (d sigma / d(h/c_r) of the h = 3 corotational search near its root).
# (Sessions 10-11 centred the study on h = 4 at rho_inf = 7.2579: README.md, "Convergence at one
# point", says how to repeat those runs.)
#   validation/coupled_onera_m6/convergence.sh OUT [RUN ...]
# RUN: base fluid_h4 fluid_h2.5 plate_4x8 plate_8x16 dt_4e-6 dt_3e-6 (default all), and m6_30k:
# input/coupled_m6_plate_wing.cfg itself (h = 1.37, far field 12.4 c_r, IMEX; 2 threads, about
# 12 min idle; session 16: sigma +16.92 1/s, README.md); the far-field study (session 17):
# ff12_h3, ff12_h2.5 (the meshes of base and fluid_h2.5 with the 30k mesh's far field,
# 12.4 c_r), ff16_h3 (h = 3 at 16 c_r); imex_h3: the base with the 30k case's integrator (IMEX
# ARK436L2SA, rtol 1e-3, cfl 10; 7x faster than RK4 at 6e-6 s, sigma the same to 3e-4 1/s), and
# ff12i_hH: fluid h = H (any value) at 12.4 c_r with that integrator; ssR_hH: far field R c_r,
# fluid h = H, that integrator and coupled.strong_symmetry = true (euler/symmetry.hpp); ss_30k:
# the 30k case with strong symmetry (THREADS threads, default 1); session 18's remeshing study:
# ss12.4_hH at H and H +- 2 % (the same size field, a new unstructured mesh), drawn with
# plot_mesh_study.py OUT 12.4 results/fluid_mesh_study.png (README.md, session 18);
# finished runs (summary.json present) are not run again. One run at a time, one thread. DELA
# (default build/bin/dela) is the executable.
mkdir -p "$1"
out=$(cd "$1" && pwd); shift
runs=${*:-base fluid_h4 fluid_h2.5 plate_4x8 plate_8x16 dt_4e-6 dt_3e-6}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
dela=${DELA:-$root/build/bin/dela}
export OMP_WAIT_POLICY=passive
base="--coupled_wing.h_over_cr=0.025 --plate_fe.structure=linear --quiet --no-plots"
# the 30k case's integrator (input/coupled_m6_plate_wing.cfg)
imex="--integrator.method=imex --integrator.table=ARKODE_ARK436L2SA_DIRK_6_3_4 --integrator.linear_solver=klu
 --integrator.dt=0 --integrator.rtol=1e-3 --integrator.atol=1e-8 --integrator.cfl=10"
for r in $runs; do
  cfg=$root/input/coupled_m6_coarse.cfg
  case $r in
    base) extra="" ;;
    m6_30k) cfg=$root/input/coupled_m6_plate_wing.cfg extra="--run.t_end=0.2 --run.output_dt=0.0005 --euler.threads=2" ;;
    fluid_h4) extra="--euler_mesh.h=4 --integrator.dt=8e-6" ;;      # CFL: cells 4/3 of h = 3
    fluid_h2.5) extra="--euler_mesh.h=2.5 --integrator.dt=5e-6" ;;
    plate_4x8) extra="--plate_fe.n_chord=4 --plate_fe.n_span=8" ;;
    plate_8x16) extra="--plate_fe.n_chord=8 --plate_fe.n_span=16" ;;
    dt_4e-6) extra="--integrator.dt=4e-6" ;;
    dt_3e-6) extra="--integrator.dt=3e-6" ;;
    ff12_h3) extra="--coupled_wing.far_field=12.4" ;;
    ff12_h2.5) extra="--coupled_wing.far_field=12.4 --euler_mesh.h=2.5 --integrator.dt=5e-6" ;;
    ff12i_h*) extra="--coupled_wing.far_field=12.4 --euler_mesh.h=${r#ff12i_h} $imex" ;;
    ss_30k) cfg=$root/input/coupled_m6_plate_wing.cfg
      extra="--coupled.strong_symmetry=true --run.t_end=0.2 --run.output_dt=0.0005 --euler.threads=${THREADS:-1}" ;;
    ss*_h*) ff=${r#ss} h=${r##*_h}
      extra="--coupled.strong_symmetry=true --coupled_wing.far_field=${ff%%_h*} --euler_mesh.h=$h $imex" ;;
    imex_h3) extra="$imex" ;;
    ff16_h3) extra="--coupled_wing.far_field=16" ;;
    *) echo "unknown run $r" >&2; exit 1 ;;
  esac
  mkdir -p "$out"
  [ -f "$out/$r/summary.json" ] || "$dela" run "$cfg" \
    --output "$out/$r" $base $extra > "$out/$r.log" 2>&1 || echo "$r: exit $? ($out/$r.log)"
done
cd "$here/../coupled_panel" && /usr/bin/python3 -c "
import os, sys
from sweep import modal_decay
out = sys.argv[1]
print('run,sigma [1/s],omega [rad/s]')
for r in sys.argv[2:]:
    h = os.path.join(out, r, 'history.csv')
    if os.path.exists(h):
        d, w = modal_decay(h, t0=0.03, order=8, oscillating=True)
        print('%s,%.4f,%.3f' % (r, -d, w))
" "$out" $runs
