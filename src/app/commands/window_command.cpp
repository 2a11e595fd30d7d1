#include "app/args.h"
namespace cglab {
int run_launch_command(std::span<const std::string>) { throw Error("window not yet implemented"); }
int run_gui_command(std::span<const std::string>) { throw Error("window not yet implemented"); }
}
