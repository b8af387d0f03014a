#include "bare_loop.hpp"

#include <cmath>
#include <numbers>

namespace wmr::bench {

BareResult bareCircleOne(double Kp, double Ki, double Kd, double k1, double k2, double k3, double k4,
                         std::size_t substeps) {
  constexpr double m = 0.65, Ic = 3.6e-5, L = 0.105, r = 0.033, d = 0.03;
  constexpr double I = Ic + m * d * d;
  constexpr double T0 = 0.1;
  constexpr double pi = std::numbers::pi;
  const double duration = 20 * pi;
  const std::size_t n = static_cast<std::size_t>(std::llround(duration / T0));
  const double h = T0 / static_cast<double>(substeps);

  double x = 2.5, y = 0.0, th = pi, v = 0.0, w = 0.0;
  double int_v = 0, int_w = 0, prev_v = 0, prev_w = 0;
  double sx = 0, sy = 0, st = 0;
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * T0;
    const double xr = 1 + std::cos(0.1 * t), yr = std::sin(0.1 * t), thr = pi / 2 + 0.1 * t;
    const double vr = 0.1, wr = 0.1;
    const double c = std::cos(th), s = std::sin(th);
    const double e1 = c * (xr - x) + s * (yr - y), e2 = -s * (xr - x) + c * (yr - y);
    double e3 = std::remainder(thr - th, 2 * pi);
    if (e3 <= -pi) e3 += 2 * pi;
    sx += (xr - x) * (xr - x);
    sy += (yr - y) * (yr - y);
    st += e3 * e3;
    const double ce = std::cos(e3), se = std::sin(e3);
    const double vc = vr * ce + k1 * e1, wc = wr + k2 * vr * e2 + k3 * vr * se;
    const double e1d = w * e2 - v + vr * ce, e2d = -w * e1 + vr * se, e3d = wr - w;
    const double vcd = -vr * se * e3d + k1 * e1d, wcd = k2 * vr * e2d + k3 * vr * ce * e3d;
    const double u1v = vcd + k4 * (vc - v), u1w = wcd + k4 * (wc - w);
    int_v += T0 * u1v;
    int_w += T0 * u1w;
    const double dv = k == 0 ? 0.0 : (u1v - prev_v) / T0, dw = k == 0 ? 0.0 : (u1w - prev_w) / T0;
    prev_v = u1v;
    prev_w = u1w;
    const double u2v = Kp * u1v + Ki * int_v + Kd * dv, u2w = Kp * u1w + Ki * int_w + Kd * dw;
    const double F = m * u2v + m * d * w * w, T = I * u2w - m * d * w * v;
    const double tr = 0.5 * (F * r + T * r / L), tl = 0.5 * (F * r - T * r / L);
    if (k == n) break;
    const double a_sum = (tr + tl) / (m * r), a_diff = (tr - tl) * L / (I * r), md_i = m * d / I;
    for (std::size_t j = 0; j < substeps; ++j) {
      // RK4 on [x, y, θ, v, ω] with the torques held
      const auto f = [&](double th_, double v_, double w_, double out[5]) {
        out[0] = v_ * std::cos(th_);
        out[1] = v_ * std::sin(th_);
        out[2] = w_;
        out[3] = a_sum - d * w_ * w_;
        out[4] = a_diff + md_i * v_ * w_;
      };
      double k1s[5], k2s[5], k3s[5], k4s[5];
      f(th, v, w, k1s);
      f(th + 0.5 * h * k1s[2], v + 0.5 * h * k1s[3], w + 0.5 * h * k1s[4], k2s);
      f(th + 0.5 * h * k2s[2], v + 0.5 * h * k2s[3], w + 0.5 * h * k2s[4], k3s);
      f(th + h * k3s[2], v + h * k3s[3], w + h * k3s[4], k4s);
      x += h / 6 * (k1s[0] + 2 * k2s[0] + 2 * k3s[0] + k4s[0]);
      y += h / 6 * (k1s[1] + 2 * k2s[1] + 2 * k3s[1] + k4s[1]);
      th += h / 6 * (k1s[2] + 2 * k2s[2] + 2 * k3s[2] + k4s[2]);
      v += h / 6 * (k1s[3] + 2 * k2s[3] + 2 * k3s[3] + k4s[3]);
      w += h / 6 * (k1s[4] + 2 * k2s[4] + 2 * k3s[4] + k4s[4]);
    }
  }
  const double count = static_cast<double>(n + 1);
  return {sx / count, sy / count, st / count, n * substeps};
}

}  // namespace wmr::bench
