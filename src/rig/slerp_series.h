#pragma once
// The coefficients of the trigonometry-free slerp (D. Eberly, "A Fast and Accurate Algorithm for
// Computing SLERP", 2011): the weights sin((1-t)θ)/sin θ and sin(tθ)/sin θ as polynomials of
// degree 8 in x = cos θ, for keys less than 1 radian apart and t in [0,1]. Shared by the scalar
// sampler and the four-joint SSE path so that both evaluate the same series.

namespace rig::slerp_series {

constexpr float kMu = 1.85298109240830f;
constexpr float kU[8] = {1.0f / 3, 1.0f / 10, 1.0f / 21, 1.0f / 36, 1.0f / 55, 1.0f / 78, 1.0f / 105, kMu / 136};
constexpr float kV[8] = {1.0f / 3, 2.0f / 5, 3.0f / 7, 4.0f / 9, 5.0f / 11, 6.0f / 13, 7.0f / 15, kMu * 8 / 17};

// Within 1e-6 of the exact weights up to θ = 1 rad (tested); wider arcs use the exact formula.
constexpr float kMinDot = 0.5403023f;  // cos(1 rad)
// Up to θ = 0.35 rad (keys up to 40 degrees apart, nearly every real clip) the first four terms
// already reach float rounding (1.3e-7, measured), so the series stops there.
constexpr float kShortSeriesMinDot = 0.9393727f;  // cos(0.35 rad)

}  // namespace rig::slerp_series
