#include "knot/Codes.h"

#include <numeric>

namespace ou::knot {

namespace {

/// Edge labels in and out of each passage.
struct EdgeLabels {
    std::vector<std::vector<int>> in, out;
};

EdgeLabels edgeLabels(const Diagram& d) {
    EdgeLabels e;
    int base = 0;
    for (const auto& list : d.passages) {
        const int k = int(list.size());
        std::vector<int> in(k), out(k);
        for (int j = 0; j < k; ++j) {
            out[j] = base + j + 1;
            in[j] = base + (j + k - 1) % k + 1;
        }
        e.in.push_back(std::move(in));
        e.out.push_back(std::move(out));
        base += k;
    }
    return e;
}

} // namespace

PdCode pdCode(const Diagram& d) {
    const EdgeLabels e = edgeLabels(d);
    const std::size_t n = d.crossings.size();
    std::vector<int> overIn(n), overOut(n);
    for (std::size_t c = 0; c < d.passages.size(); ++c) {
        for (std::size_t j = 0; j < d.passages[c].size(); ++j) {
            const Passage& p = d.passages[c][j];
            if (p.over) {
                overIn[p.crossing] = e.in[c][j];
                overOut[p.crossing] = e.out[c][j];
            }
        }
    }
    PdCode code;
    for (std::size_t c = 0; c < d.passages.size(); ++c) {
        // In the order of the incoming edges 1, 2, ...: edge 1 leaves passage 0, so passage 0 comes last.
        const std::size_t k = d.passages[c].size();
        for (std::size_t step = 1; step <= k; ++step) {
            const std::size_t j = step % k;
            const Passage& p = d.passages[c][j];
            if (p.over) {
                continue;
            }
            const int a = e.in[c][j], cc = e.out[c][j];
            // Counterclockwise from the incoming under-strand: for a positive crossing the next edge is the
            // outgoing over-strand.
            if (d.crossings[p.crossing].sign > 0) {
                code.push_back({a, overOut[p.crossing], cc, overIn[p.crossing]});
            } else {
                code.push_back({a, overIn[p.crossing], cc, overOut[p.crossing]});
            }
        }
    }
    return code;
}

std::string pdText(const PdCode& code) {
    std::string s = "PD[";
    for (std::size_t i = 0; i < code.size(); ++i) {
        s += (i ? ", X[" : "X[");
        for (int k = 0; k < 4; ++k) {
            s += k ? ", " : "";
            s += std::to_string(code[i][k]);
        }
        s += "]";
    }
    return s + "]";
}

std::vector<std::vector<int>> gaussCode(const Diagram& d) {
    std::vector<std::vector<int>> code;
    for (const auto& list : d.passages) {
        std::vector<int> g;
        for (const Passage& p : list) {
            g.push_back(p.over ? p.crossing + 1 : -(p.crossing + 1));
        }
        code.push_back(std::move(g));
    }
    return code;
}

std::string gaussText(const Diagram& d) {
    std::string s;
    for (const auto& g : gaussCode(d)) {
        for (std::size_t i = 0; i < g.size(); ++i) {
            s += i ? " " : "";
            s += std::to_string(g[i]);
        }
        s += "\n";
    }
    s += "signs:";
    for (const Crossing& c : d.crossings) {
        s += c.sign > 0 ? " +1" : " -1";
    }
    return s + "\n";
}

} // namespace ou::knot
