#include "args.h"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace ccs_cli {

bool parse_double_arg(const std::string &s, double *out)
{
    if (s.empty()) return false;
    char *end = nullptr;
    errno = 0;
    double d = std::strtod(s.c_str(), &end);
    if (*end != '\0' || errno == ERANGE || !std::isfinite(d)) return false;
    *out = d;
    return true;
}

bool parse_int_arg(const std::string &s, int *out)
{
    if (s.empty()) return false;
    char *end = nullptr;
    errno = 0;
    long v = std::strtol(s.c_str(), &end, 10);
    if (*end != '\0' || errno == ERANGE || v < INT_MIN || v > INT_MAX) return false;
    *out = static_cast<int>(v);
    return true;
}

int parse_scheme_option(int argc, char **argv, int *i, SchemeChoice &scheme, bool *delta_given,
                        std::string &err)
{
    std::string a = argv[*i];
    if (a != "--scheme" && a != "--delta") return 0;
    if (*i + 1 >= argc) {
        err = a + " needs a value";
        return -1;
    }
    std::string v = argv[++*i];
    if (a == "--scheme") {
        if (v == "cc") {
            scheme.use_default = false;
            scheme.scheme.rule = ccs_rule_catmull_clark;
            scheme.scheme.delta = 1.0;
        } else if (v == "paper") {
            scheme.use_default = false;
            scheme.scheme.rule = ccs_rule_paper;
        } else if (v == "tuned") {
            scheme.use_default = false;
            scheme.scheme.rule = ccs_rule_tuned;
            scheme.scheme.delta = 0.0;
        } else {
            err = "--scheme must be cc, paper or tuned, not '" + v + "'";
            return -1;
        }
        return 1;
    }
    double d;
    if (!parse_double_arg(v, &d) || d < 0 || d > 1) {
        err = "--delta must be a number in [0,1], not '" + v + "'";
        return -1;
    }
    scheme.scheme.delta = d;
    *delta_given = true;
    return 1;
}

bool finish_scheme(SchemeChoice &scheme, bool rule_given, bool delta_given, std::string &err)
{
    if (!rule_given) {
        if (delta_given) {  // --delta alone means the paper's rule
            scheme.use_default = false;
            scheme.scheme.rule = ccs_rule_paper;
        }
        return true;
    }
    if (scheme.scheme.rule != ccs_rule_paper && delta_given) {
        err = "--delta applies to --scheme paper only";
        return false;
    }
    if (scheme.scheme.rule == ccs_rule_paper && !delta_given) scheme.scheme.delta = CCS_DELTA_DEFAULT;
    return true;
}

int parse_boundary_option(int argc, char **argv, int *i, BoundaryChoice &boundary, std::string &err)
{
    std::string a = argv[*i];
    if (a != "--boundary") return 0;
    if (*i + 1 >= argc) {
        err = a + " needs a value";
        return -1;
    }
    std::string v = argv[++*i];
    if (v == "edge-and-corner") {
        boundary.mode = ccs_boundary_edge_and_corner;
    } else if (v == "edge-only") {
        boundary.mode = ccs_boundary_edge_only;
    } else {
        err = "--boundary must be edge-and-corner or edge-only, not '" + v + "'";
        return -1;
    }
    boundary.given = true;
    return 1;
}

int usage_error(const std::string &command, const std::string &message)
{
    std::fprintf(stderr, "ccsmooth%s%s: %s\n", command.empty() ? "" : " ", command.c_str(),
                 message.c_str());
    std::fprintf(stderr, "Try 'ccsmooth %s%s--help'.\n", command.c_str(), command.empty() ? "" : " ");
    return kExitUsage;
}

}  // namespace ccs_cli
