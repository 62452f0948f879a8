// dubins_robustness: how often OMPL 1.5.2's Dubins solver aborts the process (Debian keeps its assertions),
// by family of pose pairs, and how far shortestDubinsCurve() (which never aborts) ends from the goal on the
// same pairs. OMPL's abort is caught with a SIGABRT handler, so that one run can count many.
// Usage: dubins_robustness [pairs per family = 1000000] [turning radius = 1] [seed = 1]
#include <csetjmp>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <random>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>

#include "ompl_pushr/state_spaces/DubinsCurve.h"

namespace ob = ompl::base;
using ompl_pushr::Pose2;

namespace
{
    sigjmp_buf abortJump;
    void onAbort(int)
    {
        siglongjmp(abortJump, 1);
    }

    /** Calls OMPL's solver; false if it aborted. */
    bool omplSurvives(const ob::DubinsStateSpace &space, const ob::State *a, const ob::State *b)
    {
        if (sigsetjmp(abortJump, 1) != 0)
            return false;
        space.dubins(a, b);
        return true;
    }

    Pose2 partner(int family, const Pose2 &from, std::mt19937_64 &rng)
    {
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        const double tiny = std::pow(10.0, -4.0 - 8.0 * std::fabs(unit(rng)));
        switch (family)
        {
            case 0:  // uniform in a 10 x 10 radii box
                return {5.0 * unit(rng), 5.0 * unit(rng), M_PI * unit(rng)};
            case 1:  // almost straight ahead with almost the same heading
            {
                const double ahead = std::pow(10.0, 0.5 + 1.5 * std::fabs(unit(rng)));
                return {from.x + ahead * std::cos(from.yaw) + tiny * unit(rng),
                        from.y + ahead * std::sin(from.yaw) + tiny * unit(rng),
                        ompl_pushr::normalizeAngle(from.yaw + tiny * unit(rng))};
            }
            case 2:  // almost the same pose
                return {from.x + tiny * unit(rng), from.y + tiny * unit(rng),
                        ompl_pushr::normalizeAngle(from.yaw + tiny * unit(rng))};
            default:  // far away
            {
                const double far = std::pow(10.0, 6.0 * std::fabs(unit(rng)));
                return {from.x + far * unit(rng), from.y + far * unit(rng), M_PI * unit(rng)};
            }
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    const long pairs = argc > 1 ? std::atol(argv[1]) : 1000000;
    const double radius = argc > 2 ? std::atof(argv[2]) : 1.0;
    const unsigned long seed = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 1;
    struct sigaction action
    {
    };
    action.sa_handler = onAbort;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_NODEFER;
    sigaction(SIGABRT, &action, nullptr);
    // OMPL's assertion messages would flood the output.
    if (std::freopen("/dev/null", "w", stderr) == nullptr)
        return 1;

    const auto space = std::make_shared<ob::DubinsStateSpace>(radius, false);
    ob::ScopedState<> a(space), b(space);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const char *names[] = {"uniform", "nearly straight ahead", "nearly identical", "far apart"};
    std::printf("%-22s %10s %12s %14s\n", "family", "pairs", "OMPL aborts", "max end error");
    for (int family = 0; family < 4; ++family)
    {
        long aborts = 0;
        double worst = 0.0;
        for (long i = 0; i < pairs; ++i)
        {
            const Pose2 from{5.0 * unit(rng), 5.0 * unit(rng), M_PI * unit(rng)};
            const Pose2 to = partner(family, from, rng);
            a[0] = from.x, a[1] = from.y, a[2] = from.yaw;
            b[0] = to.x, b[1] = to.y, b[2] = to.yaw;
            aborts += omplSurvives(*space, a.get(), b.get()) ? 0 : 1;
            const ompl_pushr::DubinsCurve curve = ompl_pushr::shortestDubinsCurve(from, to, radius);
            const Pose2 end = ompl_pushr::endOfDubinsCurve(from, curve, radius);
            const bool samePose = std::hypot(to.x - from.x, to.y - from.y) < 1e-6 * radius &&
                                  std::fabs(ompl_pushr::angleDifference(to.yaw, from.yaw)) < 1e-6;
            if (!samePose)  // joined by a straight of their distance, as in OMPL
                worst = std::max(worst, (std::hypot(end.x - to.x, end.y - to.y) / radius +
                                         std::fabs(ompl_pushr::angleDifference(end.yaw, to.yaw))) /
                                            (1.0 + curve.length()));
        }
        std::printf("%-22s %10ld %12ld %14.2e\n", names[family], pairs, aborts, worst);
        std::fflush(stdout);
    }
    return 0;
}
