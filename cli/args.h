// Small helpers for command-line parsing shared by the subcommands.
#ifndef CCS_CLI_ARGS_H
#define CCS_CLI_ARGS_H

#include <string>

#include "surface_loader.h"

// Help text of --scheme/--delta, shared by the subcommands (a literal, so
// it concatenates with the rest of each help text).
#define CCS_CLI_SCHEME_HELP                                                     \
    "  --scheme cc|paper|tuned\n"                                               \
    "                      subdivision rule at extraordinary vertices: cc\n"     \
    "                      (plain Catmull-Clark), paper (the paper's face-point\n" \
    "                      blend; default delta*(n) per valence), tuned\n"        \
    "                      (bounded curvature at every valence); default: paper\n" \
    "  --delta D           the paper's blend weight in [0,1] (implies paper;\n"   \
    "                      not with cc or tuned)\n"

// Help text of --boundary, shared likewise.
#define CCS_CLI_BOUNDARY_HELP                                                   \
    "  --boundary edge-and-corner|edge-only\n"                                  \
    "                      boundary interpolation of open meshes, as OpenSubdiv's\n" \
    "                      (boundary vertices of one face interpolated, or\n"     \
    "                      smooth like the others); default: the OBJ's\n"         \
    "                      't interpolateboundary' (1 edge-and-corner, 2\n"       \
    "                      edge-only), else edge-and-corner\n"

// What the commands make of an OBJ's OpenSubdiv tags, shared likewise.
#define CCS_CLI_TAGS_HELP                                                       \
    "OpenSubdiv tags: 't interpolateboundary', 't corner' (vertex sharpness),\n" \
    "'t crease' (edge sharpness, edges by vertex pairs) and 't creasemethod'\n" \
    "(normal or chaikin) are honoured as OpenSubdiv reads them: a later tag on\n" \
    "a vertex or edge replaces an earlier one, negative sharpness is 0\n"       \
    "(smooth), 10 or more infinitely sharp, values in between semi-sharp,\n"   \
    "evaluated exactly. Other tags are named in a warning and ignored.\n"

namespace ccs_cli {

// Exit codes.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // input, evaluation or output error
constexpr int kExitUsage = 2;    // bad arguments

// Whole-string number parsers; false on junk, overflow or NaN.
bool parse_double_arg(const std::string &s, double *out);
bool parse_int_arg(const std::string &s, int *out);

// Parses --scheme/--delta at argv[*i] (advancing *i past a value). Returns
// 1 when consumed, 0 when argv[*i] is not a scheme option, -1 on error.
int parse_scheme_option(int argc, char **argv, int *i, SchemeChoice &scheme,
                        bool *delta_given, std::string &err);
// Checks the combination after all options are read.
bool finish_scheme(SchemeChoice &scheme, bool rule_given, bool delta_given, std::string &err);

// Parses --boundary at argv[*i], as parse_scheme_option.
int parse_boundary_option(int argc, char **argv, int *i, BoundaryChoice &boundary, std::string &err);

// Prints "ccsmooth: message" and a hint to stderr; returns kExitUsage.
int usage_error(const std::string &command, const std::string &message);

}  // namespace ccs_cli

#endif
