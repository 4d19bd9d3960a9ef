// Times fuzzylite 6.0 on the controller of conformance/exact/seed.fis over the same fixed
// inputs as our criterion benchmark (benches/peers.rs), and measures its error against the
// exact reference grid. Part of benches/peers/run.sh; prints one line per resolution:
//   fuzzylite <resolution> <ns_per_inference> <max_abs_error_vs_exact_grid>
#include <fl/Headers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

struct Row { double angle, distance, right, left; };

static std::vector<Row> read_grid(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);  // header
    std::vector<Row> rows;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        Row r{};
        char c;
        std::istringstream s(line);
        s >> r.angle >> c >> r.distance >> c >> r.right >> c >> r.left;
        rows.push_back(r);
    }
    return rows;
}

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s seed.fis reference_grid.csv [resolution...]\n", argv[0]);
        return 2;
    }
    std::vector<int> resolutions;
    for (int i = 3; i < argc; ++i) resolutions.push_back(std::atoi(argv[i]));
    if (resolutions.empty()) resolutions = {101, 1000};

    std::unique_ptr<fl::Engine> engine(fl::FisImporter().fromFile(argv[1]));
    fl::InputVariable* angle = engine->getInputVariable(0);
    fl::InputVariable* distance = engine->getInputVariable(1);
    fl::OutputVariable* right = engine->getOutputVariable(0);
    fl::OutputVariable* left = engine->getOutputVariable(1);
    const std::vector<Row> grid = read_grid(argv[2]);

    // The same 1024 inputs as benches/peers.rs: a golden-ratio (R2) sequence over the ranges.
    std::vector<std::pair<double, double>> inputs;
    for (unsigned i = 0; i < 1024; ++i) {
        double u = std::fmod(i * 0.6180339887498949, 1.0);
        double v = std::fmod(i * 0.7548776662466928, 1.0);
        inputs.emplace_back((u * 2.0 - 1.0) * 3.1416, v * 25.0);
    }

    for (int resolution : resolutions) {
        right->setDefuzzifier(new fl::Centroid(resolution));
        left->setDefuzzifier(new fl::Centroid(resolution));

        double max_err = 0.0;
        for (const Row& r : grid) {
            angle->setValue(r.angle);
            distance->setValue(r.distance);
            engine->process();
            max_err = std::max({max_err, std::fabs(right->getValue() - r.right),
                                std::fabs(left->getValue() - r.left)});
        }

        // Median of 15 batches of one pass over the inputs.
        std::vector<double> batches;
        double sink = 0.0;
        for (int b = 0; b < 15; ++b) {
            auto t0 = std::chrono::steady_clock::now();
            for (const auto& x : inputs) {
                angle->setValue(x.first);
                distance->setValue(x.second);
                engine->process();
                sink += right->getValue() + left->getValue();
            }
            auto t1 = std::chrono::steady_clock::now();
            batches.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / inputs.size());
        }
        std::sort(batches.begin(), batches.end());
        std::printf("fuzzylite %d %.1f %.3e\n", resolution, batches[batches.size() / 2], max_err);
        if (sink == 42.0) std::printf(" ");  // keep the work observable
    }
    return 0;
}
