// Parametrised half wing on a symmetry plane in a half-sphere far field (3-D tetrahedra), the
// fluid mesh of the wing case builder (models/coupled/wing_case.hpp, [coupled_wing]). Metres;
// x streamwise, y spanwise (root at y = 0), z up; no twist, no dihedral.
//
// The builder writes a copy of this file with the planform and the section assigned in front of
// it (assignments made before a DefineConstant win over its default and over -setnumber), so the
// mesh cache hashes both; run alone it meshes its defaults (a NACA 0010 thickness form):
//   gmsh -3 input/coupled_wing.geo -setnumber h 2 -format msh41 -o wing.msh
//
// Planform: root chord c_r at y = 0 with the leading edge at x = 0, tip chord c_t at y = b with
// its leading edge at x = x_le_t; straight leading and trailing edges. The section is the same at
// every station, scaled by the local chord: upper and lower ordinates su[], sl[] (z/c) at the
// stations sx[] (x/c, strictly inside (0, 1), increasing), with the leading edge at (0, 0) and a
// sharp trailing edge at (1, 0), so that the wing's planform is exactly the plate's (every wall
// node projects inside it; coupled/surface_map.hpp). The wing is a ruled loft (OCC ThruSections)
// of the root and tip sections: at every span station its section is the root section scaled to
// the local chord, as for the plate planform.
//
// Far field: a half-sphere of radius R c_r about the mid root chord. Sizes (in root chords,
// times the study parameter h): wall h s_wall, leading- and trailing-edge lines h s_le, h s_te,
// growing as h (s + g d / c_r) with the distance d from them and from the wall (as in
// input/onera_m6.geo, whose sizes these are for c_r = 0.8059 m: h = 1.37 gives its 30k mesh).
// Physical groups: surfaces "wall" (all wing surfaces, upper and lower: the surface map sorts
// them by the side of the plate), "symmetry", "farfield"; volume "fluid".

SetFactory("OpenCASCADE");

DefineConstant[
  h = {1, Min 0.2, Max 8, Name "Parameters/h"},
  R = {12.4, Min 3, Max 200, Name "Parameters/R (root chords)"},
  c_r = {1, Name "Parameters/c_r"},
  c_t = {0.562, Name "Parameters/c_t"},
  b = {1.484, Name "Parameters/b"},
  x_le_t = {0.857, Name "Parameters/x_le_t"},
  s_wall = {0.0372, Name "Parameters/s_wall"},
  s_le = {0.00993, Name "Parameters/s_le"},
  s_te = {0.00993, Name "Parameters/s_te"},
  g = {0.3, Name "Parameters/g"}
];

If (!Exists(sx))
  // Default section: NACA 0010 thickness form with the closed-trailing-edge coefficient -0.1036.
  sx[] = {}; su[] = {}; sl[] = {};
  n_ = 60;
  For i In {1:n_-1}
    x_ = 0.5 * (1 - Cos(Pi * i / n_));
    t_ = 5 * 0.10 * (0.2969 * Sqrt(x_) - 0.1260 * x_ - 0.3516 * x_^2 + 0.2843 * x_^3 - 0.1036 * x_^4);
    sx[] += x_; su[] += t_; sl[] += -t_;
  EndFor
EndIf

// The nose spline runs from the last station before x/c = 0.22 (upper) through the leading edge
// to the same station (lower), so the leading edge lies inside a spline and is smooth.
i_s = 0;
For i In {0:#sx()-1}
  If (sx(i) < 0.22)
    i_s = i;
  EndIf
EndFor

Macro Section  // (x0_, y0_, c_) -> loop_
  pte = newp; Point(pte) = {x0_ + c_, y0_, 0};
  up[] = {pte};
  For i In {#sx()-1:i_s:-1}
    p = newp; Point(p) = {x0_ + sx(i) * c_, y0_, su(i) * c_}; up[] += p;
  EndFor
  nose[] = {up(#up()-1)};
  For i In {i_s-1:0:-1}
    p = newp; Point(p) = {x0_ + sx(i) * c_, y0_, su(i) * c_}; nose[] += p;
  EndFor
  p = newp; Point(p) = {x0_, y0_, 0}; nose[] += p;
  For i In {0:i_s}
    p = newp; Point(p) = {x0_ + sx(i) * c_, y0_, sl(i) * c_}; nose[] += p;
  EndFor
  lo[] = {nose(#nose()-1)};
  For i In {i_s+1:#sx()-1}
    p = newp; Point(p) = {x0_ + sx(i) * c_, y0_, sl(i) * c_}; lo[] += p;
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
// Cut at the chord plane z = 0 into an upper and a lower part, so that the leading edge is a
// mesh line: the facets of the upper (and of the lower) surface then cover exactly the planform,
// and every Gauss point of the plate finds a face above and below it (coupled/surface_map.hpp).
// (The builder refuses a section whose surfaces cross the chord line.)
big = 2 * (b + c_r + c_t + Abs(x_le_t));
top = newv; Box(top) = {-big, -big, 0, 2 * big, 2 * big, big};
bot = newv; Box(bot) = {-big, -big, -big, 2 * big, 2 * big, big};
wu() = BooleanIntersection{ Volume{wing}; }{ Volume{top}; Delete; };
wl() = BooleanIntersection{ Volume{wing}; Delete; }{ Volume{bot}; Delete; };

x_c = 0.5 * c_r;
Rm = R * c_r;
ball = newv; Sphere(ball) = {x_c, 0, 0, Rm};
half = newv; Box(half) = {x_c - Rm - 1, 0, -Rm - 1, 2 * Rm + 2, Rm + 1, 2 * Rm + 2};
dom() = BooleanIntersection{ Volume{ball}; Delete; }{ Volume{half}; Delete; };
fluid() = BooleanDifference{ Volume{dom(0)}; Delete; }{ Volume{wu(), wl()}; Delete; };

eps = 1e-6 * c_r;
sym() = Surface In BoundingBox{x_c - Rm - 1, -eps, -Rm - 1, x_c + Rm + 1, eps, Rm + 1};
// (OCC bounding boxes of spline faces are loose by ~1 % of the chord: a margin of 0.03 c_r)
zmax = 0; zmin = 0;
For i In {0:#sx()-1}
  zmax = Max(zmax, su(i)); zmin = Min(zmin, sl(i));
EndFor
m_ = 0.03 * c_r;
x_hi = Max(c_r, x_le_t + c_t);
x_lo = Min(0, x_le_t);
wall() = Surface In BoundingBox{x_lo - m_, -m_, zmin * c_r - m_, x_hi + m_, b + m_, zmax * c_r + m_};
all() = Boundary{ Volume{fluid(0)}; };
far() = all();
far() -= sym();
far() -= wall();

// Size: h c_r min(s_le + g d_le/c_r, s_te + g d_te/c_r, s_wall + g d_wall/c_r), d_le and d_te
// the distances to the (straight) leading- and trailing-edge lines, d_wall to the wing.
le_n = Sqrt(x_le_t^2 + b^2);
ule_x = x_le_t / le_n; ule_y = b / le_n;
te0 = c_r; te_dx = x_le_t + c_t - te0; te_n = Sqrt(te_dx^2 + b^2);
ute_x = te_dx / te_n; ute_y = b / te_n;
Field[1] = Distance; Field[1].SurfacesList = {wall()}; Field[1].NumPointsPerCurve = 60;
Field[2] = MathEval;
Field[2].F = Sprintf("%.17g * Min(Min(%.17g + %.17g * Sqrt(Max(x*x + y*y + z*z - (%.17g*x + %.17g*y)^2, 0)), %.17g + %.17g * Sqrt(Max((x - %.17g)^2 + y*y + z*z - (%.17g*(x - %.17g) + %.17g*y)^2, 0))), %.17g + %.17g * F1)",
                     h * c_r, s_le, g / c_r, ule_x, ule_y, s_te, g / c_r, te0, ute_x, te0, ute_y, s_wall, g / c_r);
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;

Physical Surface("wall") = {wall()};
Physical Surface("symmetry") = {sym()};
Physical Surface("farfield") = {far()};
Physical Volume("fluid") = {fluid(0)};
