// Times fuzzylite 6.0 on a .fis model over fixed inputs (one row of input values per line,
// as `cargo bench --bench runtime -- --write-models DIR` writes them), with the centroid at
// each resolution given; with --grid, also its error against an exact reference grid (rows
// `input1,input2,output1,output2`). Part of benches/peers/run.sh; prints one line per
// resolution:
//   fuzzylite <model> <resolution> <ns_per_inference> <max_abs_error_vs_grid or nan>
#include <fl/Headers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

// The rows of `path` (values separated by `sep`), each with at least `width` values.
static std::vector<std::vector<double>> read_rows(const std::string& path, char sep, bool header,
                                                  std::size_t width) {
    std::ifstream in(path);
    if (!in) {
        std::fprintf(stderr, "cannot read %s\n", path.c_str());
        std::exit(2);
    }
    std::string line;
    if (header) std::getline(in, line);
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::replace(line.begin(), line.end(), sep, ' ');
        std::istringstream s(line);
        std::vector<double> row;
        double v;
        while (s >> v) row.push_back(v);
        if (row.size() < width) {
            std::fprintf(stderr, "%s: a row has %zu values, not %zu\n", path.c_str(), row.size(), width);
            std::exit(2);
        }
        rows.push_back(row);
    }
    return rows;
}

int main(int argc, char** argv) {
    std::string grid_path;
    int a = 1;
    if (argc > 2 && std::strcmp(argv[1], "--grid") == 0) {
        grid_path = argv[2];
        a = 3;
    }
    if (argc - a < 2) {
        std::fprintf(stderr, "usage: %s [--grid GRID.csv] MODEL.fis INPUTS [resolution...]\n", argv[0]);
        return 2;
    }
    const std::string model = argv[a];
    std::vector<int> resolutions;
    for (int i = a + 2; i < argc; ++i) resolutions.push_back(std::atoi(argv[i]));
    if (resolutions.empty()) resolutions = {101, 1000};

    std::unique_ptr<fl::Engine> engine(fl::FisImporter().fromFile(model));
    const std::size_t ni = engine->numberOfInputVariables();
    const std::size_t no = engine->numberOfOutputVariables();
    const std::vector<std::vector<double>> inputs = read_rows(argv[a + 1], ' ', false, ni);
    std::string name = model.substr(model.find_last_of('/') + 1);
    name = name.substr(0, name.find_last_of('.'));

    for (int resolution : resolutions) {
        for (std::size_t o = 0; o < no; ++o)
            engine->getOutputVariable(o)->setDefuzzifier(new fl::Centroid(resolution));

        double max_err = NAN;
        if (!grid_path.empty()) {
            max_err = 0.0;
            bool nan = false;
            for (const auto& r : read_rows(grid_path, ',', true, ni + no)) {
                for (std::size_t i = 0; i < ni; ++i) engine->getInputVariable(i)->setValue(r[i]);
                engine->process();
                for (std::size_t o = 0; o < no; ++o) {
                    const double d = std::fabs(engine->getOutputVariable(o)->getValue() - r[ni + o]);
                    nan = nan || std::isnan(d);
                    max_err = std::max(max_err, d);
                }
            }
            if (nan) max_err = NAN;  // an output that is NaN somewhere has no error bound
        }

        // Median of 5 batches of one pass over the inputs (benches/peers/run.sh calls this
        // in turn with our engines, several times).
        std::vector<double> batches;
        double sink = 0.0;
        for (int b = 0; b < 5; ++b) {
            auto t0 = std::chrono::steady_clock::now();
            for (const auto& x : inputs) {
                for (std::size_t i = 0; i < ni; ++i) engine->getInputVariable(i)->setValue(x[i]);
                engine->process();
                for (std::size_t o = 0; o < no; ++o) sink += engine->getOutputVariable(o)->getValue();
            }
            auto t1 = std::chrono::steady_clock::now();
            batches.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / inputs.size());
        }
        std::sort(batches.begin(), batches.end());
        std::printf("fuzzylite %s %d %.1f %.3e\n", name.c_str(), resolution, batches[batches.size() / 2], max_err);
        if (sink == 42.0) std::printf(" ");  // keep the work observable
    }
    return 0;
}
