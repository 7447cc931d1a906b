// ccsmooth command-line tool: dispatches to the subcommands.
#include <cstdio>
#include <cstring>
#include <new>
#include <string>

#include "args.h"
#include "ccsmooth.h"
#include "commands.h"

namespace {

const char kUsage[] =
    "Usage: ccsmooth COMMAND [options]\n"
    "\n"
    "Exact evaluation of Catmull-Clark subdivision surfaces: plain (cc), the\n"
    "paper's scheme with smoother extraordinary points (paper), or the tuned\n"
    "rule with bounded curvature at every valence (tuned).\n"
    "\n"
    "Commands:\n"
    "  tessellate IN.obj -o OUT.glb|OUT.gltf   limit surface as a glTF 2.0 mesh\n"
    "  eval MESH.obj < samples                 evaluate 'face u v' lines\n"
    "  info IN.obj                             mesh statistics and support\n"
    "  curvature MESH.obj                      curvature growth towards each\n"
    "                                          extraordinary point (CSV)\n"
    "\n"
    "Run 'ccsmooth COMMAND --help' for the options of a command.\n"
    "  --version   print the version\n";

}  // namespace

int main(int argc, char **argv)
{
    using namespace ccs_cli;
    if (argc < 2) {
        std::fputs(kUsage, stderr);
        return kExitUsage;
    }
    std::string c = argv[1];
    try {
        if (c == "tessellate") return run_tessellate(argc - 2, argv + 2);
        if (c == "eval") return run_eval(argc - 2, argv + 2);
        if (c == "info") return run_info(argc - 2, argv + 2);
        if (c == "curvature") return run_curvature(argc - 2, argv + 2);
    } catch (const std::bad_alloc &) {
        std::fprintf(stderr, "ccsmooth: out of memory\n");
        return kExitFailure;
    }
    if (c == "-h" || c == "--help" || c == "help") {
        std::fputs(kUsage, stdout);
        return kExitOk;
    }
    if (c == "--version") {
        std::printf("ccsmooth %d.%d.%d\n", CCSMOOTH_VERSION_MAJOR, CCSMOOTH_VERSION_MINOR,
                    CCSMOOTH_VERSION_PATCH);
        return kExitOk;
    }
    return usage_error("", "unknown command '" + c + "'");
}
