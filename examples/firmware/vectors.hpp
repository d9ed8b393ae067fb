// Fixed test vectors shared by the firmware (app.cpp) and its host reference (host_reference.cpp),
// and the one line format both print, so tests/test_embedded.py can compare them line by line.
// Integer-only generation: the Cortex-M0 build must not touch floating point.
#pragma once

#include <cstdint>

namespace fw {

// Inputs of the fuzzy systems as raw Q16.16: a 32-bit LCG (Numerical Recipes constants) mapped
// onto [-1.25, 1.25] (beyond the [-1, 1] universes, so clamping is exercised), plus edge values.
constexpr int kFuzzyVectors = 64;
constexpr std::int32_t kEdgeInputs[] = {0, 65536, -65536, 21845, -21845, 43691, 1, -1, 98304, -98304};
constexpr int kEdges = static_cast<int>(sizeof kEdgeInputs / sizeof kEdgeInputs[0]);

struct Lcg {
  std::uint32_t s;
  std::int32_t next_input() noexcept {  // raw Q16.16 in [-81920, 81920]
    s = s * 1664525u + 1013904223u;
    return static_cast<std::int32_t>((s >> 8) % 163841u) - 81920;
  }
};
// Input k of the 49-rule system (two inputs) and of the 7-rule system (one input).
inline void fuzzy_inputs(int k, std::int32_t* e, std::int32_t* de, std::int32_t* s) noexcept {
  if (k < kEdges) {
    *e = kEdgeInputs[k];
    *de = kEdgeInputs[(k * 3 + 1) % kEdges];
    *s = kEdgeInputs[k];
    return;
  }
  Lcg g{static_cast<std::uint32_t>(k) * 2654435761u};
  *e = g.next_input();
  *de = g.next_input();
  *s = g.next_input();
}

// The float controller run: FuzzyPDGravity (7 rules, defaults_for) on pelican<float>(), from
// rest at q = 0 to a step at (pi/10, pi/30), Ts = 1 ms, plant by rk4_step with 10 substeps.
constexpr int kControlSteps = 200;
constexpr int kControlPrintEvery = 10;
constexpr int kSubsteps = 10;
constexpr float kQ1Target = 0.31415927f, kQ2Target = 0.10471976f;
constexpr float kSubstep = 1e-4f;
// The URDF arm run (generated/ur5_model.hpp, fuzzyarm.models.to_header of models.ur5()): a step
// of every joint from the UR5's upright pose, 0.05 rad (and -0.05 on joints 2, 4, 6).
constexpr float kUr5Start[6] = {0.0f, -1.5707964f, 0.0f, -1.5707964f, 0.0f, 0.0f};
constexpr float kUr5Step[6] = {0.05f, -0.05f, 0.05f, -0.05f, 0.05f, -0.05f};

// Output: "<tag> <k> <field> ..." lines, integers in decimal and floats as their IEEE-754 bits
// in hex (exact on both sides), then "done".
template <class Out>
struct Printer {
  Out out;  // out(const char*, int len)
  void str(const char* s) noexcept {
    int n = 0;
    while (s[n]) ++n;
    out(s, n);
  }
  void i32(std::int32_t v) noexcept {
    char b[12];
    int n = 0;
    std::uint32_t u = v < 0 ? 0u - static_cast<std::uint32_t>(v) : static_cast<std::uint32_t>(v);
    do {
      b[n++] = static_cast<char>('0' + u % 10);
      u /= 10;
    } while (u);
    char o[13];
    int m = 0;
    o[m++] = ' ';
    if (v < 0) o[m++] = '-';
    while (n) o[m++] = b[--n];
    out(o, m);
  }
  void hex32(std::uint32_t v) noexcept {
    char o[10];
    o[0] = ' ';
    for (int i = 0; i < 8; ++i) o[1 + i] = "0123456789abcdef"[(v >> (28 - 4 * i)) & 15u];
    out(o, 9);
  }
  void end() noexcept { out("\n", 1); }
};

}  // namespace fw
