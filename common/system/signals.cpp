#include "common/system/signals.h"

#include <csignal>
#include <initializer_list>
#include <unistd.h>

namespace cgfs {

namespace {

void (*g_cleanup)() noexcept = nullptr;

extern "C" void QuitOnSignal(int signal) {
    if (g_cleanup != nullptr)
        g_cleanup();
    ::_exit(128 + signal);
}

} // namespace

void QuitOnSignals(void (*cleanup)() noexcept) {
    g_cleanup = cleanup;
    struct sigaction action {};
    action.sa_handler = QuitOnSignal;
    sigemptyset(&action.sa_mask);
    for (int signal : {SIGINT, SIGTERM, SIGHUP})
        ::sigaction(signal, &action, nullptr);
    ::signal(SIGXFSZ, SIG_IGN);
}

} // namespace cgfs
