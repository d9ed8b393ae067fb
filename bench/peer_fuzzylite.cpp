// fuzzyarm-bench-fuzzylite: fuzzyarm's fuzzy engine against fuzzylite 6 on the same systems,
// loaded from the same .fis files (tests/data/*.fis), at the same centroid grid: fuzzylite's
// Centroid integrates `resolution` midpoint cells, which is our `midpoint` integration at the
// same N. Results are compared on every input before anything is timed.
//
//   fuzzyarm-bench-fuzzylite [--smoke] [--data=DIR]
//
// fuzzylite is GPL: it is linked into this executable only, never into the library.
#include "bench_common.hpp"

#include <fl/Headers.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzyarm/fuzzy/fis.hpp"
#include "fuzzyarm/fuzzy/system.hpp"

namespace fb = fuzzyarm_bench;
namespace fz = fuzzyarm::fuzzy;

namespace {

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// fuzzylite reads MATLAB .fis; our "%fuzzyarm" extension lines are comments for MATLAB but not
// for fuzzylite's importer, so they are dropped here.
std::string without_extension_lines(const std::string& text) {
  std::string out, line;
  std::istringstream in(text);
  while (std::getline(in, line))
    if (line.rfind("%", 0) != 0) out += line + "\n";
  return out;
}

int run(const std::string& file, const char* label, int resolution, long calls, int repeats) {
  const std::string text = read_file(file);
  if (text.empty()) {
    std::printf("peer fuzzylite %s: cannot read %s\n", label, file.c_str());
    return 1;
  }
  auto spec = fz::parse_fis(text);
  if (!spec) {
    std::printf("peer fuzzylite %s: parse_fis failed: %s\n", label, spec.error().message());
    return 1;
  }
  fz::SystemSpec s = *spec;
  s.integration = fz::Integration::midpoint;
  s.resolution = resolution;
  auto ours = fz::compile<double>(s);
  if (!ours) {
    std::printf("peer fuzzylite %s: compile failed: %s\n", label, ours.error().message());
    return 1;
  }
  std::unique_ptr<fl::Engine> engine(fl::FisImporter().fromString(without_extension_lines(text)));
  std::string status;
  if (!engine->isReady(&status)) {
    std::printf("peer fuzzylite %s: engine not ready: %s\n", label, status.c_str());
    return 1;
  }
  for (std::size_t o = 0; o < engine->numberOfOutputVariables(); ++o) {
    auto* d = dynamic_cast<fl::IntegralDefuzzifier*>(engine->getOutputVariable(o)->getDefuzzifier());
    if (!d) {
      std::printf("peer fuzzylite %s: output %zu has no integral defuzzifier\n", label, o);
      return 1;
    }
    d->setResolution(resolution);
  }
  const int n_in = ours->num_inputs();
  if (static_cast<int>(engine->numberOfInputVariables()) != n_in || engine->numberOfOutputVariables() != 1) {
    std::printf("peer fuzzylite %s: variable counts differ\n", label);
    return 1;
  }
  constexpr int kInputs = 4096;
  std::vector<double> in(static_cast<std::size_t>(kInputs) * n_in);
  fb::Rng rng(7);
  for (auto& v : in) v = rng.uniform(-1.0, 1.0);  // inside the universe: fuzzylite does not clamp inputs
  std::vector<fl::InputVariable*> vars;
  for (int i = 0; i < n_in; ++i) vars.push_back(engine->getInputVariable(static_cast<std::size_t>(i)));
  fl::OutputVariable* out_var = engine->getOutputVariable(0);
  const fz::SystemView<double>& view = ours->view();
  auto theirs_at = [&](long k) {
    const double* x = &in[static_cast<std::size_t>(k & (kInputs - 1)) * n_in];
    for (int i = 0; i < n_in; ++i) vars[static_cast<std::size_t>(i)]->setValue(x[i]);
    engine->process();
    return static_cast<double>(out_var->getValue());
  };
  auto ours_at = [&](long k) {
    double y = 0;
    view.evaluate(&in[static_cast<std::size_t>(k & (kInputs - 1)) * n_in], &y);
    return y;
  };
  double worst = 0;
  for (long k = 0; k < kInputs; ++k) worst = std::fmax(worst, std::fabs(ours_at(k) - theirs_at(k)));
  const bool agree = worst <= 1e-12;
  std::printf("peer fuzzylite %s centroid midpoint N=%d: max |diff| %.3g over %d inputs (%s)\n", label,
              resolution, worst, kInputs, agree ? "agree" : "DISAGREE");
  volatile double sink = 0;
  const double t_ours = fb::median_ns_per_call([&](long k) { sink = sink + ours_at(k); }, calls, repeats);
  const double t_theirs =
      fb::median_ns_per_call([&](long k) { sink = sink + theirs_at(k); }, calls / 20 + 1, repeats);
  std::printf(
      "peer fuzzylite %s centroid midpoint N=%d: fuzzyarm %.1f ns/eval, fuzzylite %.1f ns/eval, "
      "fuzzylite/fuzzyarm %.1fx (thread CPU time, median of %d)\n",
      label, resolution, t_ours, t_theirs, t_theirs / t_ours, repeats);
  return agree ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = std::string(FUZZYARM_SOURCE_DIR) + "/tests/data";
  bool smoke = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--smoke") == 0)
      smoke = true;
    else if (std::strncmp(argv[i], "--data=", 7) == 0)
      data = argv[i] + 7;
    else {
      std::fprintf(stderr, "usage: %s [--smoke] [--data=DIR]\n", argv[0]);
      return 1;
    }
  }
  std::printf("fuzzylite %s (scalar of %zu bytes)\n", fl::fuzzylite::version().c_str(), sizeof(fl::scalar));
  const long calls = smoke ? 20000 : 200000;  // at N = 100; scaled by 100 / N
  const int repeats = smoke ? 3 : 11;
  int rc = 0;
  for (int n : {100, 1000}) {
    rc |= run(data + "/pd_rule_base.fis", "49 rules", n, calls * 100 / n, repeats);
    rc |= run(data + "/single_input_rule_base.fis", "7 rules", n, calls * 100 / n, repeats);
  }
  return rc;
}
