#pragma once
// SIGINT, SIGTERM and SIGHUP set a flag instead of killing the launcher, so that a
// run or a sweep can stop its children and clean up before it exits.
namespace nmg::launcher {

void install_interrupt_handlers();
bool interrupted();

}  // namespace nmg::launcher
