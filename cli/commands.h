// The subcommands of the ccsmooth tool. Each takes the arguments after its
// name and returns the process exit status.
#ifndef CCS_CLI_COMMANDS_H
#define CCS_CLI_COMMANDS_H

namespace ccs_cli {

int run_tessellate(int argc, char **argv);
int run_eval(int argc, char **argv);
int run_info(int argc, char **argv);
int run_curvature(int argc, char **argv);

}  // namespace ccs_cli

#endif
