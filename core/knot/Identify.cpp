#include "knot/Identify.h"

#include "io/OutputFile.h"
#include "knot/Census.h"
#include "knot/Invariants.h"
#include "knot/KnotTableData.h"
#include "knot/LinkTable.h"
#include "knot/ReginaLink.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <link/examplelink.h>
#include <map>
#include <mutex>
#include <numeric>
#include <packet/packet.h>
#include <set>
#include <snappea/snappeatriangulation.h>
#include <sstream>
#include <triangulation/dim3.h>
#include <unordered_map>

namespace ou::knot {

using detail::Candidate;
using detail::censusCandidates;
using detail::censusIndex;
using detail::IndexedKnot;
using detail::linkOfSignature;
using detail::unpaddedName;

namespace {

using Poly = regina::Laurent<regina::Integer>;
using Poly2 = regina::Laurent2<regina::Integer>;

// ---------------------------------------------------------------------------------------------------------
// A hash of the Jones polynomial that is multiplicative under connected sum: its value at √t = x0 modulo a
// prime. Used only to find candidate factor pairs quickly; every candidate is then checked exactly.

constexpr std::uint64_t hashPrime = 2147483647ULL; // 2^31 − 1
constexpr std::uint64_t hashPoint = 1234567ULL;

std::uint64_t mulMod(std::uint64_t a, std::uint64_t b) {
    return a * b % hashPrime;
}

std::uint64_t powMod(std::uint64_t a, std::uint64_t e) {
    std::uint64_t r = 1;
    while (e) {
        if (e & 1) {
            r = mulMod(r, a);
        }
        a = mulMod(a, a);
        e >>= 1;
    }
    return r;
}

std::uint64_t invMod(std::uint64_t a) {
    return powMod(a, hashPrime - 2);
}

std::uint64_t jonesHash(const Poly& p) {
    if (p.isZero()) {
        return 0;
    }
    const std::uint64_t inv = invMod(hashPoint);
    std::uint64_t sum = 0;
    for (long e = p.minExp(); e <= p.maxExp(); ++e) {
        const regina::Integer& c = p[e];
        if (c.isZero()) {
            continue;
        }
        regina::Integer m = c % regina::Integer(long(hashPrime));
        if (m < 0) {
            m += regina::Integer(long(hashPrime));
        }
        const std::uint64_t cv = std::uint64_t(m.longValue());
        const std::uint64_t xe =
            e >= 0 ? powMod(hashPoint, std::uint64_t(e)) : powMod(inv, std::uint64_t(-e));
        sum = (sum + mulMod(cv, xe)) % hashPrime;
    }
    return sum;
}

using detail::mirrored;

// ---------------------------------------------------------------------------------------------------------
// The tables.

struct TableEntry {
    std::string name;
    int crossingNumber = 0;
    bool amphichiral = false;
    Poly jones;
    Poly2 homfly;
    Poly2 homflyMirror;
    int strands = 1;
    std::vector<int> braid;
};

struct LinkEntry {
    const detail::TableLink* link = nullptr;
    Poly bracket, bracketMirror;
};

std::vector<std::vector<std::string>> readTsv(const char* text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') {
            continue;
        }
        if (header) {
            header = false;
            continue;
        }
        std::vector<std::string> fields;
        std::string field;
        std::istringstream ls(line);
        while (std::getline(ls, field, '\t')) {
            fields.push_back(field);
        }
        if (line.back() == '\t') {
            fields.emplace_back();
        }
        rows.push_back(std::move(fields));
    }
    return rows;
}

int crossingNumberOf(const std::string& name) {
    return std::stoi(name.substr(0, name.find('_')));
}

} // namespace

regina::Link detail::braidClosure(int strands, const std::vector<int>& word) {
    std::vector<int> signs;
    std::vector<std::vector<int>> along(strands); // passages of the strand that starts in each position
    std::vector<int> at(strands);                 // which starting strand is in each position
    for (int i = 0; i < strands; ++i) {
        at[i] = i;
    }
    for (std::size_t k = 0; k < word.size(); ++k) {
        const int g = std::abs(word[k]) - 1;
        const bool positive = word[k] > 0;
        const int crossing = int(k) + 1;
        signs.push_back(positive ? 1 : -1);
        along[at[g]].push_back(positive ? crossing : -crossing);
        along[at[g + 1]].push_back(positive ? -crossing : crossing);
        std::swap(at[g], at[g + 1]);
    }
    std::vector<int> endsAt(strands); // starting strand -> position where it ends
    for (int p = 0; p < strands; ++p) {
        endsAt[at[p]] = p;
    }
    std::vector<bool> used(strands, false);
    std::vector<std::vector<int>> components;
    for (int s = 0; s < strands; ++s) {
        if (used[s]) {
            continue;
        }
        std::vector<int> seq;
        for (int cur = s; !used[cur]; cur = endsAt[cur]) {
            used[cur] = true;
            seq.insert(seq.end(), along[cur].begin(), along[cur].end());
        }
        components.push_back(std::move(seq));
    }
    return regina::Link::fromData(signs.begin(), signs.end(), components.begin(), components.end());
}

namespace {

using detail::braidClosure;

struct Tables {
    std::vector<TableEntry> knots;
    std::vector<LinkEntry> links;
    std::map<std::string, std::string> common;
    /// Every everyday name of each entry, as plainName writes it -> the table name.
    std::map<std::string, std::string> byEverydayName;
    /// Jones hash of each nontrivial knot in each chirality -> (index, mirror).
    std::unordered_multimap<std::uint64_t, std::pair<int, bool>> byJonesHash;
    std::vector<std::uint64_t> hash, hashMirror;
};

/// Lower case, spaces and hyphens dropped, and a trailing "knot" or "(closed)": "Figure-eight knot" and
/// "figure eight" alike.
std::string plainName(std::string name) {
    std::string out;
    for (const char ch : name) {
        if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '#' || ch == '*') {
            out += char(std::tolower(static_cast<unsigned char>(ch)));
        }
    }
    for (const std::string tail : {"closed", "knot"}) {
        if (out.size() > tail.size() && out.ends_with(tail)) {
            out.erase(out.size() - tail.size());
        }
    }
    return out;
}

const Tables& tables() {
    static const Tables t = [] {
        Tables t;
        std::set<std::string> amphichiral;
        for (const auto& row : readTsv(data::amphichiralTsv)) {
            amphichiral.insert(row.at(0));
        }
        for (const auto& row : readTsv(data::rolfsenBraidsTsv)) {
            TableEntry e;
            e.name = row.at(0);
            e.crossingNumber = crossingNumberOf(e.name);
            e.amphichiral = amphichiral.count(e.name) > 0;
            std::vector<int> word;
            std::istringstream ws(row.size() > 2 ? row[2] : "");
            std::string g;
            while (std::getline(ws, g, ',')) {
                if (!g.empty()) {
                    word.push_back(std::stoi(g));
                }
            }
            e.strands = std::stoi(row.at(1));
            e.braid = word;
            const regina::Link link = braidClosure(e.strands, word);
            e.jones = link.jones();
            e.homfly = link.homfly();
            e.homflyMirror = mirrored(e.homfly);
            t.knots.push_back(std::move(e));
        }
        for (std::size_t i = 0; i < t.knots.size(); ++i) {
            const TableEntry& e = t.knots[i];
            t.hash.push_back(jonesHash(e.jones));
            t.hashMirror.push_back(jonesHash(mirrored(e.jones)));
            if (e.crossingNumber > 0) {
                t.byJonesHash.emplace(t.hash.back(), std::pair(int(i), false));
                t.byJonesHash.emplace(t.hashMirror.back(), std::pair(int(i), true));
            }
        }
        for (const auto& row : readTsv(data::commonKnotNamesTsv)) {
            if (row.size() > 1 && !row[1].empty()) {
                t.common[row[0]] = row[1].substr(0, row[1].find(';'));
                std::istringstream names(row[1]);
                std::string one;
                while (std::getline(names, one, ';')) {
                    if (row[0] != "name" && !plainName(one).empty()) {
                        t.byEverydayName[plainName(one)] = row[0];
                    }
                }
            }
        }
        for (const detail::TableLink& l : detail::rolfsenLinks()) {
            const Poly b = detail::normalisedBracket(l.link.bracket());
            t.links.push_back({&l, b, detail::mirroredBracket(b)});
        }
        return t;
    }();
    return t;
}

// ---------------------------------------------------------------------------------------------------------

std::string star(const std::string& name, bool mirror) {
    return mirror ? name + "*" : name;
}

/// Prime knots of the Rolfsen table that fit: on the HOMFLY-PT polynomial, or on the Jones polynomial when
/// the diagram was too large for HOMFLY-PT (`homfly` null).
std::vector<Candidate> primeCandidates(const Poly& jones, const Poly2* homfly, int maxCrossings) {
    std::vector<Candidate> out;
    for (const TableEntry& e : tables().knots) {
        if (e.crossingNumber > maxCrossings) {
            continue;
        }
        const bool same = homfly ? e.homfly == *homfly : e.jones == jones;
        const bool mirror = homfly ? e.homflyMirror == *homfly : mirrored(e.jones) == jones;
        if (same && mirror) {
            out.push_back({e.name, false, e.crossingNumber, e.amphichiral});
        } else if (same || mirror) {
            out.push_back(
                {star(e.name, mirror && !e.amphichiral), mirror && !e.amphichiral, e.crossingNumber, true});
        }
    }
    return out;
}

/// Connected sums of two nontrivial table knots that fit (crossing numbers adding up to at most the bound).
std::vector<Candidate> compositeCandidates(const Poly& jones, const Poly2* homfly, int maxCrossings) {
    const Tables& t = tables();
    const std::uint64_t h = jonesHash(jones);
    std::set<std::string> seen;
    std::vector<Candidate> out;
    if (h == 0) {
        return out;
    }
    for (std::size_t i = 0; i < t.knots.size(); ++i) {
        const TableEntry& a = t.knots[i];
        if (a.crossingNumber == 0 || a.crossingNumber + 3 > maxCrossings) {
            continue;
        }
        for (int am = 0; am < 2; ++am) {
            const std::uint64_t ha = am ? t.hashMirror[i] : t.hash[i];
            if (ha == 0) {
                continue;
            }
            const std::uint64_t need = mulMod(h, invMod(ha));
            const auto range = t.byJonesHash.equal_range(need);
            for (auto it = range.first; it != range.second; ++it) {
                const auto [j, bm] = it->second;
                const TableEntry& b = t.knots[j];
                if (a.crossingNumber + b.crossingNumber > maxCrossings) {
                    continue;
                }
                if (homfly) {
                    const Poly2 product = (am ? a.homflyMirror : a.homfly) * (bm ? b.homflyMirror : b.homfly);
                    if (!(product == *homfly)) {
                        continue;
                    }
                } else if (!((am ? mirrored(a.jones) : a.jones) * (bm ? mirrored(b.jones) : b.jones) ==
                             jones)) {
                    continue;
                }
                std::string fa = star(a.name, am && !a.amphichiral), fb = star(b.name, bm && !b.amphichiral);
                const auto key = [](const std::string& s) { return std::pair(crossingNumberOf(s), s); };
                if (key(fb) < key(fa)) {
                    std::swap(fa, fb);
                }
                const std::string name = fa + "#" + fb;
                if (seen.insert(name).second) {
                    out.push_back({name, false, a.crossingNumber + b.crossingNumber, true});
                }
            }
        }
    }
    return out;
}

std::string mirrorOfComposite(const std::string& name) {
    std::vector<std::string> parts;
    std::istringstream in(name);
    std::string f;
    while (std::getline(in, f, '#')) {
        const bool starred = !f.empty() && f.back() == '*';
        std::string base = starred ? f.substr(0, f.size() - 1) : f;
        const auto& knots = tables().knots;
        const auto it =
            std::find_if(knots.begin(), knots.end(), [&](const TableEntry& e) { return e.name == base; });
        const bool amph = it != knots.end() && it->amphichiral;
        parts.push_back(starred || amph ? base : base + "*");
    }
    std::sort(parts.begin(), parts.end(), [](const std::string& a, const std::string& b) {
        return std::pair(crossingNumberOf(a), a) < std::pair(crossingNumberOf(b), b);
    });
    std::string out;
    for (const auto& p : parts) {
        out += out.empty() ? "" : "#";
        out += p;
    }
    return out;
}

void nameComposite(KnotIdentification& r) {
    const auto& common = tables().common;
    if (auto it = common.find(r.knot); it != common.end()) {
        r.name = it->second;
        r.mirror = false;
        return;
    }
    if (auto it = common.find(mirrorOfComposite(r.knot)); it != common.end()) {
        r.name = it->second;
        r.mirror = true;
    }
}

std::string joinNames(const std::vector<std::string>& names) {
    std::string s;
    for (std::size_t i = 0; i < names.size(); ++i) {
        s += i == 0 ? "" : i + 1 == names.size() ? " or " : ", ";
        s += names[i];
    }
    return s;
}

/// The isomorphism signature of Regina's simplified triangulation of the knot's complement. Equal signatures
/// mean homeomorphic complements, hence (Gordon–Luecke) the same knot up to mirror image; different ones
/// prove nothing, since simplification need not reach the same triangulation.
std::string complementSignature(const regina::Link& link) {
    return link.complement(true).isoSig();
}

/// The table knot or connected sum a candidate names, as a Regina link; nullopt for census names.
std::optional<regina::Link> candidateLink(const std::string& name) {
    // Every factor named: "3_1#" or "#4_1" or "3_1##4_1" names no sum.
    if (name.empty() || name.front() == '#' || name.back() == '#' || name.find("##") != std::string::npos) {
        return std::nullopt;
    }
    std::optional<regina::Link> result;
    std::istringstream in(name);
    std::string factor;
    while (std::getline(in, factor, '#')) {
        const bool starred = !factor.empty() && factor.back() == '*';
        const std::string base = starred ? factor.substr(0, factor.size() - 1) : factor;
        const auto& knots = tables().knots;
        const auto it =
            std::find_if(knots.begin(), knots.end(), [&](const TableEntry& e) { return e.name == base; });
        if (it == knots.end()) {
            return std::nullopt;
        }
        regina::Link l = braidClosure(it->strands, it->braid);
        if (starred) {
            l.reflect();
        }
        if (result) {
            result->composeWith(l);
        } else {
            result = std::move(l);
        }
    }
    return result;
}

/// The hyperbolic volume of the complement when SnapPea (inside Regina) finds a geometric structure.
std::optional<double> hyperbolicVolume(const regina::Link& link) {
    try {
        const regina::SnapPeaTriangulation snap(link);
        if (snap.isNull() || snap.solutionType() != regina::SnapPeaTriangulation::geometric_solution) {
            return std::nullopt;
        }
        return snap.volume();
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

/// Drop the candidates whose complement has a different hyperbolic volume from the knot's (both found by
/// SnapPea with a geometric solution; the volumes of knots up to 10 crossings differ by far more than the
/// tolerance when they differ at all), and every connected sum when the knot is hyperbolic.
bool ruleOutByVolume(std::vector<Candidate>& found, const regina::Link& link) {
    const auto own = hyperbolicVolume(link);
    if (!own) {
        return false;
    }
    std::vector<Candidate> kept;
    for (const Candidate& c : found) {
        if (c.knot.find('#') != std::string::npos) {
            continue; // a hyperbolic knot is prime
        }
        const auto l = candidateLink(c.knot);
        const auto v = l ? hyperbolicVolume(*l) : std::nullopt;
        if (!v || std::abs(*v - *own) <= 1e-6 * std::max(1.0, *own)) {
            kept.push_back(c);
        }
    }
    if (kept.empty() || kept.size() == found.size()) {
        return false;
    }
    found = std::move(kept);
    return true;
}

/// Keep the one candidate whose complement is the knot's, when exactly one is.
bool decideByComplement(std::vector<Candidate>& found, const regina::Link& link) {
    static std::mutex mutex;
    static std::map<std::string, std::string> cache;
    std::vector<std::string> sigs;
    for (const Candidate& c : found) {
        std::lock_guard lock(mutex);
        auto it = cache.find(c.knot);
        if (it == cache.end()) {
            const auto l = candidateLink(c.knot);
            if (!l) {
                return false;
            }
            it = cache.emplace(c.knot, complementSignature(*l)).first;
        }
        sigs.push_back(it->second);
    }
    const std::string own = complementSignature(link);
    int matches = 0;
    std::size_t at = 0;
    for (std::size_t i = 0; i < sigs.size(); ++i) {
        if (sigs[i] == own) {
            ++matches;
            at = i;
        }
    }
    if (matches != 1) {
        return false;
    }
    found = {found[at]};
    return true;
}

/// The knots with these invariants: the table's primes and sums of two, and from 11 crossings the census.
std::vector<Candidate> candidatesFor(const Poly& jones, const Poly2* homfly, int n,
                                     const IdentifyOptions& options, std::string& censusNote) {
    std::vector<Candidate> found = primeCandidates(jones, homfly, n);
    const auto composite = compositeCandidates(jones, homfly, n);
    found.insert(found.end(), composite.begin(), composite.end());
    // The census also where a sum fits: a prime census knot can share every polynomial with one (KnotInfo's
    // 12n_500 and 3_1*#7_5), and the complement or its volume then decides, or both are candidates.
    const bool sumFits = std::any_of(
        found.begin(), found.end(), [](const Candidate& c) { return c.knot.find('#') != std::string::npos; });
    if ((found.empty() || sumFits) && n >= 11 && options.useCensus) {
        const auto census = censusCandidates(options, std::min(n, 14), jones, homfly, censusNote);
        found.insert(found.end(), census.begin(), census.end());
    }
    return found;
}

/// Name the knot as the one candidate found; `ruledOut`, the others that the complement or volume ruled out.
void nameAs(KnotIdentification& r, const Candidate& c, const regina::Link& link,
            const std::vector<std::string>& ruledOut) {
    r.knot = c.knot;
    r.mirror = c.mirror;
    r.inTable = true;
    if (r.knot.find('#') != std::string::npos) {
        nameComposite(r);
        r.note =
            "a composite knot: the invariants are those of " + r.knot + " and of no prime knot in the table";
    } else {
        r.name = commonName(r.knot.back() == '*' ? r.knot.substr(0, r.knot.size() - 1) : r.knot);
        r.chiralityKnown = c.chiralityKnown;
        if (int(link.size()) <= detail::maxTorusCrossings) {
            if (std::string torus = detail::torusName(link); !torus.empty()) {
                r.alsoNamed.push_back(std::move(torus));
            }
        }
        if (!c.chiralityKnown) {
            r.note = "the invariants cannot tell " + r.knot + " from its mirror image";
        }
    }
    if (r.knot == "0_1") {
        r.name = "unknot";
    }
    if (!ruledOut.empty()) {
        r.note += std::string(r.note.empty() ? "" : "; ") + "the polynomials also fit " +
                  joinNames(ruledOut) + ", but only the complement of " + r.knot +
                  " is the knot's (Regina's triangulations)";
    }
}

/// Name a knot (n crossings) that no table has: a torus knot by its invariants, or say what was searched.
void nameUntabled(KnotIdentification& r, const regina::Link& link, int n, const IdentifyOptions& options,
                  const std::string& censusNote) {
    if (const std::string torus = detail::torusName(link); !torus.empty()) {
        r.knot = torus;
        r.inTable = true;
        r.note =
            "named by its invariants: no knot of the tables has them, and the torus knot " + torus + " does";
        return;
    }
    r.note = "not in the table: no knot of the Rolfsen table (up to 10 crossings), nor a sum of two, has "
             "these invariants";
    if (n >= 11 && !options.useCensus) {
        r.note += "; Regina's census of 11 to 14 crossings was not searched";
    } else if (n >= 11 && !censusNote.empty()) {
        r.note += "; " + censusNote;
    } else if (n >= 11) {
        r.note +=
            ", and no knot of Regina's census of 11 to " + std::to_string(std::min(n, 14)) + " crossings";
    }
    if (n > 14) {
        r.note += "; the diagram still has " + std::to_string(n) + " crossings after simplification";
    }
}

void identifyKnot(KnotIdentification& r, regina::Link& link, const IdentifyOptions& options) {
    const Poly& jones = link.jones();
    std::optional<Poly2> homflyValue;
    if (int(link.size()) <= options.maxHomflyCrossings) {
        homflyValue = link.homfly();
    }
    const Poly2* homfly = homflyValue ? &*homflyValue : nullptr;
    int n = int(link.size());
    std::string censusNote;
    std::vector<Candidate> found = candidatesFor(jones, homfly, n, options, censusNote);
    if (found.size() != 1 && n > 0 && n <= options.exhaustiveSimplifyUpTo) {
        regina::Link copy(link, false);
        if (copy.simplifyExhaustive(1)) {
            n = int(copy.size());
            r.simplifiedCrossings = n;
            found = candidatesFor(jones, homfly, n, options, censusNote);
        }
    }
    std::vector<std::string> ruledOut;
    if (found.size() > 1) {
        for (const Candidate& c : found) {
            ruledOut.push_back(c.knot);
        }
        if (decideByComplement(found, link) || (ruleOutByVolume(found, link) && found.size() == 1)) {
            ruledOut.erase(std::find(ruledOut.begin(), ruledOut.end(), found.front().knot));
        } else {
            ruledOut.clear();
        }
    }
    if (found.size() == 1) {
        nameAs(r, found.front(), link, ruledOut);
        return;
    }
    if (found.empty()) {
        nameUntabled(r, link, n, options, censusNote);
        return;
    }
    for (const Candidate& c : found) {
        r.candidates.push_back(c.knot);
    }
    r.note = "the invariants do not tell " + joinNames(r.candidates) + " apart";
}

/// The parts of a split diagram: the groups of components that share no crossing with one another, each
/// as a link of its own (a component without crossings is an unknot by itself). One part when the diagram
/// is connected.
std::vector<regina::Link> splitParts(const regina::Link& link) {
    const std::size_t count = link.countComponents();
    std::vector<std::size_t> group(count);
    std::iota(group.begin(), group.end(), 0);
    for (std::size_t a = 0; a < count; ++a) {
        for (std::size_t b = 0; b < a; ++b) {
            const regina::StrandRef sa = link.component(a), sb = link.component(b);
            if (sa && sb && group[b] == b && link.connected(sa.crossing(), sb.crossing())) {
                group[a] = group[b];
                break;
            }
        }
    }
    std::vector<regina::Link> parts;
    for (std::size_t g = 0; g < count; ++g) {
        if (group[g] != g) {
            continue;
        }
        if (!link.component(g)) {
            parts.emplace_back(1);
            continue;
        }
        std::map<std::size_t, int> renumbered; // crossing index -> 1-based number in the part
        std::vector<int> signs;
        std::vector<std::vector<int>> components;
        for (std::size_t c = 0; c < count; ++c) {
            if (group[c] != g) {
                continue;
            }
            std::vector<int> passages;
            const regina::StrandRef start = link.component(c);
            regina::StrandRef strand = start;
            do {
                const std::size_t k = strand.crossing()->index();
                if (!renumbered.count(k)) {
                    renumbered[k] = int(renumbered.size()) + 1;
                    signs.push_back(strand.crossing()->sign());
                }
                passages.push_back(strand.strand() == 1 ? renumbered[k] : -renumbered[k]);
                ++strand;
            } while (strand != start);
            components.push_back(std::move(passages));
        }
        parts.push_back(
            regina::Link::fromData(signs.begin(), signs.end(), components.begin(), components.end()));
    }
    return parts;
}

/// A link of two or more components, none apart from the rest: named from Rolfsen's table (as LinkInfo
/// names it where the program knows LinkInfo's name) by its normalised bracket and the linking numbers of
/// its components, which neither depends on how the components are oriented; the torus links by name too.
/// Where several links of the table fit, they are given as candidates and none is chosen.
void identifyLink(KnotIdentification& r, regina::Link& link) {
    const int n = int(link.size());
    if (n == 0) {
        r.knot = "unlink";
        r.name = std::to_string(r.components) + "-component unlink";
        r.inTable = true;
        return;
    }
    const Poly b = detail::normalisedBracket(link.bracket());
    const std::vector<long> linking = detail::absoluteLinkingNumbers(link);
    std::vector<std::pair<const detail::TableLink*, bool>> fits; // (link, mirror)
    for (const LinkEntry& l : tables().links) {
        if (l.link->components != r.components || l.link->crossingNumber > n || l.link->linking != linking) {
            continue;
        }
        if (l.bracket == b) {
            fits.emplace_back(l.link, false);
        } else if (l.bracketMirror == b) {
            fits.emplace_back(l.link, true);
        }
    }
    const std::string torus = detail::torusName(r.components, b, linking);
    if (fits.empty()) {
        if (!torus.empty()) {
            r.knot = torus;
            r.inTable = true;
            r.name = "the torus link " + torus;
            return;
        }
        r.note = "not in the table: a " + std::to_string(r.components) +
                 "-component link that is none of Rolfsen's links of up to 9 crossings";
        return;
    }
    if (fits.size() > 1) {
        for (const auto& [l, mirror] : fits) {
            r.candidates.push_back(star(l->name(), mirror));
        }
        r.note = "the invariants fit several links of the table";
        return;
    }
    const auto [l, isMirror] = fits.front();
    r.knot = star(l->name(), isMirror);
    r.mirror = isMirror;
    r.inTable = true;
    r.name = commonName(l->name());
    if (!l->linkInfoName.empty()) {
        r.alsoNamed.push_back(l->rolfsenName);
    }
    if (!torus.empty()) {
        r.alsoNamed.push_back(torus);
    }
}

/// A split link: each part named by itself, "3_1 ⊔ 0_1" (the trefoil and an unknot apart from it), parts
/// with more crossings first.
void identifySplit(KnotIdentification& r, std::vector<regina::Link> parts, const IdentifyOptions& options) {
    std::sort(parts.begin(), parts.end(), [](const regina::Link& a, const regina::Link& b) {
        return a.size() != b.size() ? a.size() > b.size() : a.countComponents() > b.countComponents();
    });
    std::vector<std::string> names;
    bool named = true;
    for (regina::Link& part : parts) {
        KnotIdentification p;
        p.components = int(part.countComponents());
        if (part.size() == 0) {
            p.knot = p.components == 1 ? "0_1" : "unlink";
        } else if (p.components == 1) {
            identifyKnot(p, part, options);
        } else {
            identifyLink(p, part);
        }
        named = named && !p.knot.empty();
        names.push_back(p.knot.empty() ? "?" : p.knot == "unlink" ? p.name : p.knot);
    }
    std::string joined;
    for (const std::string& n : names) {
        joined += (joined.empty() ? "" : " ⊔ ") + n;
    }
    r.note = "a split link: its parts lie apart (" + joined + ")";
    if (named) {
        r.knot = joined;
        r.inTable = true;
    }
}

/// A knot named in SnapPy's spelling of the Hoste–Thistlethwaite table ("K12a123", "K11n34") in KnotInfo's
/// ("12a_123"); a link in LinkInfo's spelling ("L7n1"), asked for once the table of links has not named it.
/// Empty when `name` is neither; empty with `error` set when it is a name this program cannot take.
std::string fromSnapPyName(const std::string& name, std::string& error) {
    std::size_t digits = 1;
    while (digits < name.size() && std::isdigit(static_cast<unsigned char>(name[digits]))) {
        ++digits;
    }
    if (name.size() < 4 || (name[0] != 'K' && name[0] != 'L') || digits == 1 || digits > 3 ||
        digits + 1 >= name.size() || (name[digits] != 'a' && name[digits] != 'n') ||
        !std::all_of(name.begin() + long(digits) + 1, name.end(),
                     [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)) != 0; })) {
        return {};
    }
    const int crossings = std::stoi(name.substr(1, digits - 1));
    if (name[0] == 'L') {
        error = "\"" + name +
                "\" is LinkInfo's name of a link, and the program knows LinkInfo's names only "
                "for L2a1, L4a1, L5a1, L6a4 and L6n1 (LinkInfo's table is not carried here): give the "
                "link by its name in Rolfsen's table (such as 7^2_1), by a code, or draw it";
        return {};
    }
    if (crossings <= 10) {
        error = "\"" + name +
                "\" is SnapPy's name in the Hoste–Thistlethwaite order, which up to 10 "
                "crossings is not Rolfsen's (K5a2 is 5_1): give the Rolfsen name (3_1 to 10_165)";
        return {};
    }
    return name.substr(1, digits - 1) + name[digits] + "_" + name.substr(digits + 1);
}

} // namespace

std::optional<regina::Link> detail::namedLink(const std::string& text,
                                              const std::filesystem::path& censusFile, std::string& error) {
    std::string name = text;
    // Everyday names first ("trefoil", "Hopf link", "square knot").
    const std::string plain = plainName(text);
    if (const auto it = tables().byEverydayName.find(plain); it != tables().byEverydayName.end()) {
        name = it->second;
    }
    if (name == "0_1" || plain == "unknot" || plain == "0_1") {
        return regina::Link(1);
    }
    if (auto link = detail::tableLinkNamed(name)) {
        return link;
    }
    if (std::string snapPy = fromSnapPyName(name, error); !snapPy.empty()) {
        name = snapPy;
    } else if (!error.empty()) {
        return std::nullopt;
    }
    if (auto link = detail::torusLink(name, error); link || !error.empty()) {
        return link;
    }
    if (auto link = candidateLink(name)) {
        return link;
    }
    // The census, by its Dowker–Thistlethwaite name as KnotInfo writes it (with or without zero padding).
    const bool starred = name.ends_with('*');
    const std::string wanted = unpaddedName(starred ? name.substr(0, name.size() - 1) : name);
    const auto bar = wanted.find('_');
    if (bar != std::string::npos && bar >= 2 && std::isdigit(static_cast<unsigned char>(wanted[0])) &&
        std::stoi(wanted.substr(0, 2)) >= 11) {
        std::lock_guard lock(detail::censusMutex());
        IdentifyOptions options;
        options.censusFile = censusFile;
        const int size = std::stoi(wanted.substr(0, 2));
        std::string note;
        const std::vector<IndexedKnot>* knots = size <= 14 ? censusIndex(options, size, note) : nullptr;
        if (!note.empty()) {
            error = note;
            return std::nullopt;
        }
        for (const IndexedKnot& k : knots ? *knots : std::vector<IndexedKnot>()) {
            if (unpaddedName(k.name) == wanted) {
                auto link = linkOfSignature(k.signature);
                if (!link) {
                    error = "the census index in " + options.cacheFolder.string() + " is damaged (" + k.name +
                            "); delete it and it is made again";
                    return std::nullopt;
                }
                if (starred) {
                    link->reflect();
                }
                return link;
            }
        }
    }
    error = "no knot or link is called \"" + text +
            "\" (names: 3_1 to 10_165 and their mirrors 3_1* ..., census knots 11a_1 to 12n_888 as KnotInfo "
            "names them and 13ah_0001 to 14nh_... as Regina does, connected sums "
            "3_1#4_1, links 2^2_1 to 10^5_3 in Rolfsen's notation (L2a1, L4a1, L5a1, L6a4 and L6n1 also by "
            "LinkInfo's "
            "names), "
            "torus knots and links T(p,q), common names such as trefoil or Borromean rings)";
    return std::nullopt;
}

std::filesystem::path defaultCacheFolder() {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
        return std::filesystem::path(xdg) / "overunder";
    }
    if (const char* home = std::getenv("HOME"); home && *home) {
        return std::filesystem::path(home) / ".cache" / "overunder";
    }
    return {};
}

std::string KnotIdentification::summary() const {
    if (components == 0) {
        return "no rope";
    }
    std::string s;
    if (!knot.empty()) {
        s = knot == "0_1" ? "unknot" : knot == "unlink" ? name : knot;
        std::string extra = knot == "0_1" || knot == "unlink" ? "" : name;
        if (mirror) {
            extra += extra.empty() ? "mirror image" : ", mirror image";
        }
        for (std::size_t i = 0; i < alsoNamed.size(); ++i) {
            extra += (i > 0 ? ", " : extra.empty() ? "also " : "; also ") + alsoNamed[i];
        }
        if (!extra.empty()) {
            s += " (" + extra + ")";
        }
    } else if (!candidates.empty()) {
        s = joinNames(candidates) + "?";
    } else {
        s = components == 1 ? "knot not in the table"
                            : std::to_string(components) + "-component link, not in the table";
    }
    if (components > 1) {
        for (const LinkingNumber& l : linkingNumbers) {
            s += ", lk(" + std::to_string(l.a + 1) + "," + std::to_string(l.b + 1) +
                 ") = " + std::to_string(l.value);
        }
    }
    return s;
}

KnotIdentification identify(const Diagram& diagram, const IdentifyOptions& options) {
    KnotIdentification r;
    r.components = int(diagram.components.size());
    r.crossings = int(diagram.crossingCount());
    r.writhe = diagram.writhe();
    r.warnings = diagram.warnings;
    for (int a = 0; a < r.components; ++a) {
        for (int b = a + 1; b < r.components; ++b) {
            r.linkingNumbers.push_back({a, b, diagram.linkingNumber(a, b)});
        }
    }
    if (r.components == 0) {
        r.note = "the scene has no rope";
        return r;
    }
    regina::Link link = detail::toRegina(diagram);
    // The bracket belongs to the diagram as drawn; the Jones and HOMFLY-PT polynomials are invariants, so
    // they are computed on the simplified diagram, which is much cheaper for a tangled scene.
    if (r.crossings <= options.maxBracketCrossings) {
        r.bracket = detail::bracketText(link.bracket());
    }
    link.intelligentSimplify();
    r.simplifiedCrossings = int(link.size());
    if (r.simplifiedCrossings > options.maxJonesCrossings) {
        r.note = "the diagram still has " + std::to_string(r.simplifiedCrossings) +
                 " crossings after simplification: too many to compute its polynomials";
        return r;
    }
    r.jones = detail::jonesText(link.jones());
    const bool homfly = r.simplifiedCrossings <= options.maxHomflyCrossings;
    if (homfly) {
        r.homfly = detail::homflyText(link.homfly());
    }
    const std::vector<regina::Link> parts =
        r.components > 1 && link.size() > 0 ? splitParts(link) : std::vector<regina::Link>();
    if (r.components == 1) {
        identifyKnot(r, link, options);
    } else if (parts.size() > 1) {
        identifySplit(r, parts, options);
    } else {
        identifyLink(r, link);
    }
    if (!homfly && r.components == 1) {
        r.note += std::string(r.note.empty() ? "" : "; ") + "HOMFLY-PT skipped (" +
                  std::to_string(r.simplifiedCrossings) +
                  " crossings), matched on the Jones polynomial alone";
    }
    return r;
}

KnotIdentification identify(const Scene& scene, const IdentifyOptions& options) {
    const Diagram diagram = buildDiagram(scene, options.diagram);
    KnotIdentification id = identify(diagram, options);
    // The components that are fixtures, and the turns of every other component round each.
    const auto isFixture = [&](const DiagramComponent& c) {
        const SceneObject* o = c.objectIds.empty() ? nullptr : scene.find(c.objectIds.front());
        return o != nullptr && o->isFixed();
    };
    for (std::size_t f = 0; f < diagram.components.size(); ++f) {
        if (!isFixture(diagram.components[f])) {
            continue;
        }
        for (std::size_t r = 0; r < diagram.components.size(); ++r) {
            if (r == f || isFixture(diagram.components[r])) {
                continue;
            }
            id.fixtureLinking.push_back({diagram.components[f].objectIds.front(),
                                         diagram.components[r].objectIds,
                                         diagram.linkingNumber(int(r), int(f))});
        }
    }
    return id;
}

std::vector<TableKnot> rolfsenTable() {
    std::vector<TableKnot> out;
    for (const TableEntry& e : tables().knots) {
        out.push_back({e.name, e.crossingNumber, e.amphichiral, detail::jonesText(e.jones),
                       detail::homflyText(e.homfly), detail::jonesText(mirrored(e.jones))});
    }
    return out;
}

std::vector<TableLinkName> linkTable() {
    std::vector<TableLinkName> out;
    for (const detail::TableLink& l : detail::rolfsenLinks()) {
        out.push_back({l.name(), l.rolfsenName, l.crossingNumber, l.components});
    }
    return out;
}

std::string commonName(const std::string& tableName) {
    const auto& common = tables().common;
    const auto it = common.find(tableName);
    return it == common.end() ? std::string() : it->second;
}

} // namespace ou::knot
