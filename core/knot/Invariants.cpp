#include "knot/Invariants.h"

#include "knot/ReginaLink.h"

#include <exception>

namespace ou::knot {

namespace detail {

regina::Link toRegina(const Diagram& d) {
    std::vector<int> signs;
    for (const Crossing& c : d.crossings) {
        signs.push_back(c.sign);
    }
    std::vector<std::vector<int>> components;
    for (const auto& list : d.passages) {
        std::vector<int> seq;
        for (const Passage& p : list) {
            seq.push_back(p.over ? p.crossing + 1 : -(p.crossing + 1));
        }
        components.push_back(std::move(seq));
    }
    return regina::Link::fromData(signs.begin(), signs.end(), components.begin(), components.end());
}

namespace {

std::string power(const std::string& var, long num, long den) {
    if (den == 1) {
        if (num == 1) {
            return var;
        }
        return num < 0 ? var + "^(" + std::to_string(num) + ")" : var + "^" + std::to_string(num);
    }
    return var + "^(" + std::to_string(num) + "/" + std::to_string(den) + ")";
}

/// Terms by increasing exponent; the variable's exponent is `e / den`.
std::string laurentText(const regina::Laurent<regina::Integer>& p, const std::string& var, long den) {
    if (p.isZero()) {
        return "0";
    }
    std::string s;
    for (long e = p.minExp(); e <= p.maxExp(); ++e) {
        const regina::Integer& c = p[e];
        if (c.isZero()) {
            continue;
        }
        const bool negative = c < 0;
        regina::Integer a = c;
        if (negative) {
            a.negate();
        }
        std::string term;
        if (e == 0) {
            term = a.stringValue();
        } else {
            long num = e, d = den;
            if (num % d == 0) {
                num /= d;
                d = 1;
            }
            term = (a == 1 ? std::string() : a.stringValue()) + power(var, num, d);
        }
        if (s.empty()) {
            if (negative) {
                s.push_back('-');
            }
            s += term;
        } else {
            s += negative ? " - " : " + ";
            s += term;
        }
    }
    return s;
}

} // namespace

std::string jonesText(const regina::Laurent<regina::Integer>& jones) {
    return laurentText(jones, "t", 2);
}

std::string homflyText(const regina::Laurent2<regina::Integer>& homfly) {
    return homfly.str("a", "z");
}

std::string bracketText(const regina::Laurent<regina::Integer>& bracket) {
    return laurentText(bracket, "A", 1);
}

} // namespace detail

Polynomials polynomials(const Diagram& diagram) {
    if (diagram.components.empty()) {
        return {};
    }
    const regina::Link link = detail::toRegina(diagram);
    return {detail::jonesText(link.jones()), detail::homflyText(link.homfly()),
            detail::bracketText(link.bracket())};
}

bool polynomialsFromPd(const PdCode& code, Polynomials& out, std::string& error) {
    try {
        const regina::Link link = regina::Link::fromPD(code.begin(), code.end());
        out = {detail::jonesText(link.jones()), detail::homflyText(link.homfly()),
               detail::bracketText(link.bracket())};
        return true;
    } catch (const std::exception& e) {
        error = std::string("Regina cannot read the PD code: ") + e.what();
        return false;
    }
}

std::string reginaPdText(const Diagram& diagram) {
    return detail::toRegina(diagram).pd();
}

int simplifiedCrossings(const Diagram& diagram) {
    regina::Link link = detail::toRegina(diagram);
    link.intelligentSimplify();
    return int(link.size());
}

std::optional<std::string> dtCode(const Diagram& diagram) {
    if (diagram.components.size() != 1 || diagram.crossings.empty()) {
        return std::nullopt;
    }
    return detail::toRegina(diagram).dt();
}

} // namespace ou::knot
