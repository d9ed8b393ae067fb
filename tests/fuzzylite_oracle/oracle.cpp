// fl_oracle FILE.fis RESOLUTION [degrees] < inputs: one row of input values per line; prints one
// row of outputs per line (%.17g). The integral defuzzifiers use RESOLUTION midpoint cells. With
// "degrees", each row also gets " |" and every rule's activation degree (fuzzylite skips rules
// whose degree is at most 1e-6: the tests use this to leave such input rows out).
// Prints "ERROR <message>" and exits 2 if fuzzylite cannot load the file.
#include <fl/Headers.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 3 && !(argc == 4 && std::string(argv[3]) == "degrees")) {
    std::fprintf(stderr, "usage: fl_oracle FILE.fis RESOLUTION [degrees] < inputs\n");
    return 1;
  }
  std::ifstream f(argv[1]);
  std::stringstream ss;
  ss << f.rdbuf();
  fl::Engine* engine = nullptr;
  try {
    engine = fl::FisImporter().fromString(ss.str());
  } catch (const std::exception& e) {
    std::printf("ERROR %s\n", e.what());
    return 2;
  }
  std::string status;
  if (!engine->isReady(&status)) {
    std::printf("ERROR not ready: %s\n", status.c_str());
    return 2;
  }
  const int resolution = std::atoi(argv[2]);
  for (std::size_t o = 0; o < engine->numberOfOutputVariables(); ++o) {
    fl::OutputVariable* ov = engine->getOutputVariable(o);
    if (fl::IntegralDefuzzifier* d = dynamic_cast<fl::IntegralDefuzzifier*>(ov->getDefuzzifier()))
      d->setResolution(resolution);
  }
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    for (std::size_t i = 0; i < engine->numberOfInputVariables(); ++i) {
      double x;
      in >> x;
      engine->getInputVariable(i)->setValue(x);
    }
    engine->process();
    for (std::size_t o = 0; o < engine->numberOfOutputVariables(); ++o)
      std::printf(o ? " %.17g" : "%.17g", engine->getOutputVariable(o)->getValue());
    if (argc == 4) {
      std::printf(" |");
      for (std::size_t b = 0; b < engine->numberOfRuleBlocks(); ++b)
        for (std::size_t r = 0; r < engine->getRuleBlock(b)->numberOfRules(); ++r)
          std::printf(" %.17g", engine->getRuleBlock(b)->getRule(r)->getActivationDegree());
    }
    std::printf("\n");
  }
  delete engine;
  return 0;
}
