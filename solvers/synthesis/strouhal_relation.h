// The circular cylinder's Strouhal number as a function of its Reynolds number, St(Re) = f_s D / U,
// from which the shedding mode takes its street's frequency when the scene does not set
// wake.strouhal. Sources, each range from the source's own fit:
//  - onset of periodic shedding at Re_c = 47: Provansal, Mathis & Boyer 1987 (J. Fluid Mech. 182,
//    1-22) and Williamson 1996 (Annu. Rev. Fluid Mech. 28, 477-539) place the Hopf bifurcation
//    at 46-49; below it the wake is steady (two attached eddies) and no street is shed;
//  - 47 <= Re <= 150, the laminar ("stable") range: Roshko 1954 (NACA Report 1191),
//    St = 0.212 - 4.5 / Re (his range starts at 50; the fit is continued down to the onset);
//  - 150 < Re < 300, the transition range, where Roshko gives no fit (irregular, two modes): the
//    straight line in Re between the two fits' end values (0.182 at 150, 0.203 at 300), which
//    stays inside the band his measurements scatter over;
//  - 300 <= Re <= 2000, the irregular range: Roshko 1954, St = 0.212 - 2.7 / Re;
//  - Re > 2000, the subcritical range: St held at the fit's value at 2000 (0.2107), within the
//    0.19-0.21 Norberg 2003 (J. Fluids Struct. 17, 57-96) compiles up to Re = 2e5; the
//    critical range above (the drag crisis) is outside what any shipped scene reaches.
// A non-circular body (the bunny) takes the same curve with D its width across the flow: the
// relation of the body the scene stands nearest to, not a measured one.
#pragma once

namespace wake {

// Re_c: below it a cylinder sheds nothing.
inline constexpr double kSheddingOnsetReynolds = 47.0;

// St at `reynolds` (dimensionless, U D / nu) by the ranges above; 0 below the onset (and for a
// non-finite or negative input).
double cylinderStrouhal(double reynolds);

}  // namespace wake
