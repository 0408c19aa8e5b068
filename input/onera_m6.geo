// ONERA M6 half-wing (sharp trailing edge) on a symmetry plane, in a half-sphere far field:
// 3-D tetrahedra. Metres; x streamwise, y spanwise (root at y = 0), z up.
//
//   gmsh -3 input/onera_m6.geo -setnumber h 1 -format msh41 -o onera_m6_h1.msh
//
// Planform (Schmitt, V. and Charpin, F., "Pressure Distributions on the ONERA-M6-Wing at
// Transonic Mach Numbers", AGARD AR-138, 1979, case B1): root chord c_r = 0.8059 m,
// semi-span b = 1.1963 m, leading-edge sweep 30 deg, taper ratio 0.562 (tip chord 0.4529 m),
// no twist, no dihedral; reference area 0.7532 m^2 and mean aerodynamic chord 0.64607 m.
// These agree with the STEP file supplied with the project's reference data
// (../shared/reference/onera_m6/AileM6_with_sharp_TE.stp, NX 7.5 export of 2016): root chord 805.9 mm to the
// blunt trailing edge, tip leading edge at x = 690.6 mm (tan 30 deg x 1196.3 mm = 690.7), tip
// chord 453.4 mm (0.5626 c_r).
//
// Section: the streamwise section is the same at every span station (to 1e-4 c where sampled,
// at y = 0, 600 and 1150 mm). The ONERA D profile of profile_ONERA-D.dat is defined normal to
// the 40 % chord generator, so its streamwise cut is not the tabulated profile (t/c 0.0978
// instead of 0.1048); the half-thicknesses below are the streamwise root section sampled from
// the STEP file by validation/euler_onera_m6/sample_section.geo (exact OCC volumes of thin
// slabs, 80 cosine-spaced stations), in root chords. The section is symmetric; its blunt base
// (half-thickness 0.00078 c at x/c = 1) is closed as in the STEP file by extending the
// surfaces to a sharp edge at x/c = x_te = 1.00578 (810.6 mm). The planform chord used for
// the reference quantities stays c_r = 0.8059 m.
//
// The wing is a ruled loft (OCC ThruSections) of the root and tip sections. The tip is cut flat
// at y = b: the test article's tip is a half body of revolution of the tip section (0.022 m
// beyond b in the STEP file), which changes the flow only in the last percent of the span
// (see validation/euler_onera_m6/README.md for the eta = 0.99 station). With round_tip = 1
// the tip is that half body of revolution (below); its sharp edges were where the flat tip's
// steady residual stalled (README, session 7).
//
// Far field: a half-sphere of radius R (default 10 m = 12.4 c_r = 8.4 b) about the mid root
// chord. Sizes, all proportional to the study parameter h: wall h*s_wall, within the leading- and
// trailing-edge lines h*s_le, h*s_te, growing with the distance d from them and from the wall as
// h*(s + g d). h = 1.37, 0.98, 0.88 give 30k, 75k, 100k nodes (validation/euler_onera_m6).
// Physical groups: surfaces "wall", "symmetry", "farfield"; volume "fluid".

SetFactory("OpenCASCADE");

DefineConstant[
  h = {1, Min 0.2, Max 8, Name "Parameters/h"},
  R = {10, Min 3, Max 100, Name "Parameters/R"},
  s_wall = {0.03, Name "Parameters/s_wall"},
  s_le = {0.008, Name "Parameters/s_le"},
  s_te = {0.008, Name "Parameters/s_te"},
  g = {0.3, Name "Parameters/g"},
  round_tip = {0, Choices {0, 1}, Name "Parameters/round_tip"}
];

c_r = 0.8059;
b = 1.1963;
taper = 0.562;
c_t = taper * c_r;
x_le_t = b * Tan(30 * Pi / 180);
x_te = 1.00578;
x_c = 0.5 * c_r;

// Streamwise half-thickness z/c at x/c, from the leading edge (0, 0) (excluded) to the sharp
// trailing edge (x_te, 0) (excluded).
sx[] = {
  0.0003877, 0.0015501, 0.0034855, 0.0061909, 0.0096621, 0.0138938, 0.0188793, 0.0246112,
  0.0310804, 0.0382771, 0.0461901, 0.0548072, 0.0641152, 0.0740997, 0.0847453, 0.0960356,
  0.1079531, 0.1204796, 0.1335956, 0.1472810, 0.1615147, 0.1762747, 0.1915382, 0.2072817,
  0.2234810, 0.2401111, 0.2571462, 0.2745603, 0.2923263, 0.3104169, 0.3288043, 0.3474600,
  0.3663553, 0.3854611, 0.4047479, 0.4241860, 0.4437453, 0.4633958, 0.4831071, 0.5028489,
  0.5225906, 0.5423019, 0.5619524, 0.5815118, 0.6009498, 0.6202366, 0.6393424, 0.6582377,
  0.6768934, 0.6952808, 0.7133714, 0.7311375, 0.7485515, 0.7655867, 0.7822167, 0.7984160,
  0.8141596, 0.8294231, 0.8441830, 0.8584167, 0.8721021, 0.8852181, 0.8977446, 0.9096621,
  0.9209524, 0.9315980, 0.9415825, 0.9508905, 0.9595076, 0.9674206, 0.9746173, 0.9810866,
  0.9868184, 0.9918040, 0.9960356, 0.9995068, 1.0022122, 1.0041476, 1.0053101};
sz[] = {
  0.0024219, 0.0064566, 0.0100142, 0.0134090, 0.0166139, 0.0195441, 0.0221224, 0.0243059,
  0.0261208, 0.0276550, 0.0290430, 0.0304026, 0.0317721, 0.0331376, 0.0344821, 0.0357967,
  0.0370709, 0.0382977, 0.0394722, 0.0405906, 0.0416500, 0.0426487, 0.0435854, 0.0444591,
  0.0452681, 0.0460101, 0.0466815, 0.0472780, 0.0477936, 0.0482219, 0.0485558, 0.0487871,
  0.0489083, 0.0489117, 0.0487908, 0.0485406, 0.0481575, 0.0476402, 0.0469896, 0.0462090,
  0.0453044, 0.0442834, 0.0431561, 0.0419335, 0.0406281, 0.0392525, 0.0378192, 0.0363404,
  0.0348272, 0.0332890, 0.0317343, 0.0301694, 0.0285995, 0.0270278, 0.0254573, 0.0238901,
  0.0223279, 0.0207728, 0.0192279, 0.0176970, 0.0161855, 0.0146995, 0.0132468, 0.0118357,
  0.0104756, 0.0091759, 0.0079460, 0.0067947, 0.0057279, 0.0047483, 0.0038576, 0.0030571,
  0.0023477, 0.0017306, 0.0012067, 0.0007770, 0.0004422, 0.0002026, 0.0000587};
i_s = 24;  // x/c = 0.2235: the nose spline runs from here (upper) through the LE to here (lower)

// One closed wire of three splines per section: upper TE -> x_s, nose x_s -> LE -> x_s, lower
// x_s -> TE, as in input/naca0012.geo (the leading edge is inside a spline, so it is smooth).
Macro Section  // (x0_, y0_, c_) -> loop_
  pte = newp; Point(pte) = {x0_ + x_te * c_, y0_, 0};
  up[] = {pte};
  For i In {#sx()-1:i_s:-1}
    p = newp; Point(p) = {x0_ + sx(i) * c_, y0_, sz(i) * c_}; up[] += p;
  EndFor
  nose[] = {up(#up()-1)};
  For i In {i_s-1:0:-1}
    p = newp; Point(p) = {x0_ + sx(i) * c_, y0_, sz(i) * c_}; nose[] += p;
  EndFor
  p = newp; Point(p) = {x0_, y0_, 0}; nose[] += p;
  For i In {0:i_s}
    p = newp; Point(p) = {x0_ + sx(i) * c_, y0_, -sz(i) * c_}; nose[] += p;
  EndFor
  lo[] = {nose(#nose()-1)};
  For i In {i_s+1:#sx()-1}
    p = newp; Point(p) = {x0_ + sx(i) * c_, y0_, -sz(i) * c_}; lo[] += p;
  EndFor
  lo[] += pte;
  c1 = newc; Spline(c1) = up[];
  c2 = newc; Spline(c2) = nose[];
  c3 = newc; Spline(c3) = lo[];
  loop_ = newll; Curve Loop(loop_) = {c1, c2, c3};
Return

x0_ = 0; y0_ = 0; c_ = c_r; Call Section;
root = loop_;
x0_ = x_le_t; y0_ = b; c_ = c_t; Call Section;
tip = loop_;
wing = newv; Ruled ThruSections(wing) = {root, tip};
If (round_tip)
  // The test article's tip: a half body of revolution of the tip section about its chord line
  // (it reaches 0.022 m = the tip's half thickness beyond b, as in the STEP file). The upper
  // half of the flat tip face, revolved by pi about the chord, ends on its lower half (the
  // section is symmetric), so the cap fuses with the loft along the tip section exactly.
  tipf = newreg; Plane Surface(tipf) = {tip};
  upbox = newv; Box(upbox) = {x_le_t - 0.1, b - 0.01, 0, c_t + 0.2, 0.02, 0.1};
  uphalf() = BooleanIntersection{ Surface{tipf}; Delete; }{ Volume{upbox}; Delete; };
  cap() = Extrude{ {1, 0, 0}, {x_le_t, b, 0}, -Pi }{ Surface{uphalf(0)}; };
  fused() = BooleanUnion{ Volume{wing}; Delete; }{ Volume{cap(1)}; Delete; };
  wing = fused(0);
EndIf

ball = newv; Sphere(ball) = {x_c, 0, 0, R};
half = newv; Box(half) = {x_c - R - 1, 0, -R - 1, 2 * R + 2, R + 1, 2 * R + 2};
dom() = BooleanIntersection{ Volume{ball}; Delete; }{ Volume{half}; Delete; };
fluid() = BooleanDifference{ Volume{dom(0)}; Delete; }{ Volume{wing}; Delete; };

eps = 1e-6;
sym() = Surface In BoundingBox{x_c - R - 1, -eps, -R - 1, x_c + R + 1, eps, R + 1};
// (OCC bounding boxes of spline faces are loose by ~1 % of the chord: a 0.02 m margin)
wall() = Surface In BoundingBox{-0.02, -0.02, -0.1, x_le_t + x_te * c_t + 0.02, b + 0.045, 0.1};
all() = Boundary{ Volume{fluid(0)}; };
far() = all();
far() -= sym();
far() -= wall();

// Size: h * min(s_le + g d_le, s_te + g d_te, s_wall + g d_wall), d_le and d_te the distances to
// the (straight) leading- and trailing-edge lines, d_wall to the wing surfaces.
ule_x = Sin(30 * Pi / 180); ule_y = Cos(30 * Pi / 180);
te0 = x_te * c_r; te_dx = x_le_t + x_te * c_t - te0; te_n = Sqrt(te_dx^2 + b^2);
ute_x = te_dx / te_n; ute_y = b / te_n;
Field[1] = Distance; Field[1].SurfacesList = {wall()}; Field[1].NumPointsPerCurve = 60;
Field[2] = MathEval;
Field[2].F = Sprintf("%.17g * Min(Min(%.17g + %.17g * Sqrt(Max(x*x + y*y + z*z - (%.17g*x + %.17g*y)^2, 0)), %.17g + %.17g * Sqrt(Max((x - %.17g)^2 + y*y + z*z - (%.17g*(x - %.17g) + %.17g*y)^2, 0))), %.17g + %.17g * F1)",
                     h, s_le, g, ule_x, ule_y, s_te, g, te0, ute_x, te0, ute_y, s_wall, g);
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;

Physical Surface("wall") = {wall()};
Physical Surface("symmetry") = {sym()};
Physical Surface("farfield") = {far()};
Physical Volume("fluid") = {fluid(0)};
