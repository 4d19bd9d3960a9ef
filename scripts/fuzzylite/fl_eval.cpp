// Evaluates a .fis, .fll or .fcl file with fuzzylite 6.0, for scripts/fuzzylite_conformance.sh.
//   fl_eval FILE ranges      prints "in LO HI" per input and "out LO HI" per output
//   fl_eval FILE RESOLUTION  reads rows of inputs on stdin, prints each row's outputs
// Every integral defuzzifier is set to RESOLUTION samples. A file fuzzylite cannot load exits 3.
// With FL_MACHEPS=x in the environment, fuzzylite's tolerance (1e-6: a rule whose activation
// is within it of 0 does not fire) is x instead.
#include <fl/Headers.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s FILE ranges|RESOLUTION\n", argv[0]);
        return 2;
    }
    const std::string path = argv[1];
    std::unique_ptr<fl::Engine> engine;
    try {
        const std::string ext = path.size() > 4 ? path.substr(path.size() - 4) : "";
        if (ext == ".fll") engine.reset(fl::FllImporter().fromFile(path));
        else if (ext == ".fcl") engine.reset(fl::FclImporter().fromFile(path));
        else engine.reset(fl::FisImporter().fromFile(path));
        std::string status;
        if (not engine->isReady(&status)) throw fl::Exception(status, FL_AT);
    } catch (std::exception& e) {
        std::fprintf(stderr, "fuzzylite cannot load %s: %s\n", path.c_str(), e.what());
        return 3;
    }
    if (std::string(argv[2]) == "ranges") {
        for (auto* v : engine->inputVariables())
            std::printf("in %.17g %.17g\n", v->getMinimum(), v->getMaximum());
        for (auto* v : engine->outputVariables())
            std::printf("out %.17g %.17g\n", v->getMinimum(), v->getMaximum());
        return 0;
    }
    const int resolution = std::atoi(argv[2]);
    if (const char* eps = std::getenv("FL_MACHEPS")) fl::fuzzylite::setMachEps(std::atof(eps));
    for (auto* v : engine->outputVariables()) {
        if (auto* d = dynamic_cast<fl::IntegralDefuzzifier*>(v->getDefuzzifier()))
            d->setResolution(resolution);
    }
    std::string line;
    while (std::getline(std::cin, line)) {
        std::istringstream in(line);
        for (auto* v : engine->inputVariables()) {
            double x;
            in >> x;
            v->setValue(x);
        }
        engine->process();
        bool first = true;
        for (auto* v : engine->outputVariables()) {
            std::printf(first ? "%.17g" : " %.17g", v->getValue());
            first = false;
        }
        std::printf("\n");
    }
    return 0;
}
