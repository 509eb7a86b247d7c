// The validation's checks of the engine against closed forms, run in-process on small scenes
// through core/: free fall, a damped collision's restitution, a sphere rolling or sliding down
// an incline, and the pore water's one-dimensional pressure diffusion against its series.
#pragma once

#include <vector>

namespace qs::app {

struct ClosedFormCheck {
  double measured = 0.0;
  double theory = 0.0;
};

// A sphere thrown in gravity for 0.5 s (velocity Verlet: exact for a constant force, up to
// rounding): the largest |x - (x0 + v0 t + g t^2/2)| over the flight, and the fall, m.
ClosedFormCheck freeFall();

// Two of the default grains (E = 70 MPa, radii 1 and 1.5 mm) colliding head on with a
// damping fraction zeta: the restitution against the no-tension linear spring-dashpot's
// (Schwager & Poeschel 2007; the contact separates when its force reaches zero).
ClosedFormCheck restitution(double zeta);

// A 1 mm grain on a plane tilted by theta (rad) with wall friction mu: its acceleration down
// the slope over [2, 10] ms against 5/7 g sin(theta) (rolling, tan(theta) <= 3.5 mu) or
// g (sin(theta) - mu cos(theta)) (sliding).
ClosedFormCheck incline(double theta, double mu);

// The pore water alone over a frozen skeleton: a column of 40 cells drained at its top,
// closed at its base, from a uniform excess pressure. Per T_v in `times`: the degree of
// dissipation and the series', and the largest |u/u0 - series| over the cells; the profiles
// (depth/H, u/u0) for the plots.
struct DiffusionCheck {
  std::vector<double> tv, degree, degree_series, profile_error;
  std::vector<std::vector<double>> depth, u, u_series;
};
DiffusionCheck diffusion(const std::vector<double>& times);

}  // namespace qs::app
