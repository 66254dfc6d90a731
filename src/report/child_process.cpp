// Running a child program (see child_process.h) with posix_spawn.
#include "report/detail/child_process.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>

extern char** environ; // the environment the child inherits (POSIX declares no header for it)

namespace platefit {

namespace {

// posix_spawn's attributes and file actions, released however the spawn ends.
class SpawnSetup {
public:
    SpawnSetup()
    {
        posix_spawnattr_init(&m_attributes);
        posix_spawn_file_actions_init(&m_actions);
    }
    ~SpawnSetup()
    {
        posix_spawn_file_actions_destroy(&m_actions);
        posix_spawnattr_destroy(&m_attributes);
    }
    SpawnSetup(const SpawnSetup&) = delete;
    SpawnSetup& operator=(const SpawnSetup&) = delete;

    posix_spawnattr_t m_attributes;
    posix_spawn_file_actions_t m_actions;
};

std::string statusText(int status)
{
    if (WIFEXITED(status)) {
        return "exited with status " + std::to_string(WEXITSTATUS(status));
    }
    return "was killed by signal " + std::to_string(WTERMSIG(status));
}

} // namespace

Status runChild(const ChildCommand& command)
{
    const std::string program = command.program.string();
    const std::string log = command.log.string();
    std::vector<std::string> words{program};
    words.insert(words.end(), command.arguments.begin(), command.arguments.end());
    std::vector<char*> argv;
    for (std::string& word : words) {
        argv.push_back(word.data());
    }
    argv.push_back(nullptr);

    SpawnSetup setup;
    // Its own process group (0: its pid), so a timeout kills its helpers too.
    posix_spawnattr_setflags(&setup.m_attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&setup.m_attributes, 0);
    posix_spawn_file_actions_addopen(&setup.m_actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&setup.m_actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_adddup2(&setup.m_actions, 1, 2);

    pid_t child = 0;
    if (const int error =
            posix_spawn(&child, program.c_str(), &setup.m_actions, &setup.m_attributes, argv.data(), environ);
        error != 0) {
        return fail("cannot start '" + program + "': " + std::strerror(error));
    }
    const auto deadline = std::chrono::steady_clock::now() + command.limit;
    int status = 0;
    while (true) {
        const pid_t done = waitpid(child, &status, WNOHANG);
        if (done == child) {
            break;
        }
        if (done < 0 && errno != EINTR) {
            return fail("cannot wait for '" + program + "': " + std::strerror(errno));
        }
        if (std::chrono::steady_clock::now() > deadline) {
            kill(-child, SIGKILL);
            waitpid(child, &status, 0);
            return fail(
                "'" + program + "' did not finish within " +
                std::to_string(std::chrono::duration_cast<std::chrono::seconds>(command.limit).count()) +
                " s");
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        return Done{};
    }
    return fail("'" + program + "' " + statusText(status));
}

} // namespace platefit
