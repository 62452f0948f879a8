// Uses a piece of each layer through the installed headers and the aggregate target only; OMPL,
// FCL and Eigen must arrive transitively. Prints "consumer ok" when every check holds.
#include <cmath>
#include <cstdio>

#include <Eigen/Core>
#include <fcl/geometry/shape/box.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <ompl_pushr/io/ScenarioLoader.h>
#include <ompl_pushr/state_spaces/CarKinematics.h>
#include <ompl_pushr/validity/Footprint.h>
#if __has_include(<ompl_pushr/state_spaces/PushReedsSheppStateSpace.h>)
#include <ompl_pushr/state_spaces/PushReedsSheppStateSpace.h>
#define CONSUMER_HAS_PUSH_SPACE 1
#endif

namespace
{
    int failures = 0;

    void check(bool condition, const char *what)
    {
        if (!condition)
        {
            std::printf("FAILED: %s\n", what);
            ++failures;
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    using namespace ompl_pushr;

    // A quarter circle at the free-driving steering limit ends one turning radius left and ahead.
    const double steering = kPaperFreeSteeringLimit;
    const double radius = turningRadius(kMushrWheelbase, steering);
    const Pose2 end = integrateControl({0.0, 0.0, 0.0}, {0.4, steering}, radius * M_PI / 2.0 / 0.4, kMushrWheelbase);
    check(std::abs(end.x - radius) < 1e-9 && std::abs(end.y - radius) < 1e-9, "integrateControl quarter turn");

    const Footprint footprint = Footprint::mushrCar();
    check(std::abs(footprint.length() - 0.5) < 1e-12, "MuSHR footprint length");

    const Eigen::Vector2d extent(footprint.length(), 2.0 * footprint.halfWidth);
    const fcl::Boxd box(extent.x(), extent.y(), 0.1);
    check(box.side[0] == footprint.length(), "FCL box from the footprint");

    ompl::base::SE2StateSpace se2;
    check(se2.getDimension() == 3, "OMPL SE(2) space");

#ifdef CONSUMER_HAS_PUSH_SPACE
    auto space = std::make_shared<PushReedsSheppStateSpace>();
    check(std::abs(space->getTurningRadius() - radius) < 1e-9, "PushReedsSheppStateSpace free turning radius");
#endif

    if (argc > 1)
    {
        const Scenario scenario = loadScenario(argv[1]);
        check(scenario.robotCount() == 4 && scenario.blockCount() == 4, "installed ex3.yaml has 4 robots, 4 blocks");
    }

    if (failures != 0)
        return 1;
    std::printf("consumer ok (radius %.4f m%s)\n", radius,
#ifdef CONSUMER_HAS_PUSH_SPACE
                ", with PushReedsSheppStateSpace"
#else
                ""
#endif
    );
    return 0;
}
