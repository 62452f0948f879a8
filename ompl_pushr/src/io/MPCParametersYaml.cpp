#include "ompl_pushr/io/MPCParametersYaml.h"

#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/InputFile.h"

namespace ompl_pushr
{
    namespace
    {
        std::string quoted(const YAML::Node &node)
        {
            if (node.IsScalar())
                return node.Scalar().substr(0, 60);
            return node.IsMap() ? "a map" : node.IsSequence() ? "a list" : "null";
        }

        class Reader
        {
        public:
            explicit Reader(std::string source) : source_(std::move(source)) {}

            double number(const YAML::Node &node, const std::string &key) const
            {
                if (!node.IsScalar())
                    fail(key, "must be a number", node);
                double value;
                try
                {
                    value = node.as<double>();
                }
                catch (const YAML::Exception &)
                {
                    fail(key, "must be a number", node);
                }
                if (!std::isfinite(value))
                    fail(key, "must be finite", node);
                return value;
            }

            unsigned count(const YAML::Node &node, const std::string &key) const
            {
                const double value = number(node, key);
                if (value < 0.0 || value != std::floor(value) || value > std::numeric_limits<unsigned>::max())
                    fail(key, "must be a non-negative whole number", node);
                return static_cast<unsigned>(value);
            }

            bool flag(const YAML::Node &node, const std::string &key) const
            {
                try
                {
                    if (node.IsScalar())
                        return node.as<bool>();
                }
                catch (const YAML::Exception &)
                {
                }
                fail(key, "must be true or false", node);
            }

            CrossTrackModel crossTrackModel(const YAML::Node &node, const std::string &key) const
            {
                if (node.IsScalar() && node.Scalar() == toString(CrossTrackModel::Path))
                    return CrossTrackModel::Path;
                if (node.IsScalar() && node.Scalar() == toString(CrossTrackModel::ReferenceLine))
                    return CrossTrackModel::ReferenceLine;
                fail(key, "must be path or reference_line", node);
            }

            [[noreturn]] void fail(const std::string &key, const std::string &problem, const YAML::Node &node) const
            {
                throw InputError(source_, key, problem, quoted(node));
            }

            const std::string &source() const { return source_; }

        private:
            std::string source_;
        };

        using Setter = std::function<void(const Reader &, const YAML::Node &, const std::string &, MPCParameters &)>;

        const std::map<std::string, Setter> &setters()
        {
            static const std::map<std::string, Setter> table = []
            {
                std::map<std::string, Setter> t;
                auto real = [&t](const char *key, double MPCParameters::*member)
                {
                    t[key] = [member](const Reader &r, const YAML::Node &n, const std::string &k, MPCParameters &p)
                    { p.*member = r.number(n, k); };
                };
                auto whole = [&t](const char *key, unsigned MPCParameters::*member)
                {
                    t[key] = [member](const Reader &r, const YAML::Node &n, const std::string &k, MPCParameters &p)
                    { p.*member = r.count(n, k); };
                };
                real("speed", &MPCParameters::speed);
                whole("rollout_count", &MPCParameters::rolloutCount);
                whole("horizon_steps", &MPCParameters::horizonSteps);
                real("step_duration", &MPCParameters::stepDuration);
                whole("steering_levels", &MPCParameters::steeringLevels);
                whole("steering_blocks", &MPCParameters::steeringBlocks);
                real("free_steering_limit", &MPCParameters::freeSteeringLimit);
                real("push_steering_limit", &MPCParameters::pushSteeringLimit);
                real("look_ahead_distance", &MPCParameters::lookAheadDistance);
                real("push_steering_lead", &MPCParameters::pushSteeringLead);
                real("progress_window", &MPCParameters::progressWindow);
                real("sample_spacing", &MPCParameters::sampleSpacing);
                t["cross_track_model"] = [](const Reader &r, const YAML::Node &n, const std::string &k,
                                            MPCParameters &p) { p.crossTrackModel = r.crossTrackModel(n, k); };
                real("cross_track_weight", &MPCParameters::crossTrackWeight);
                real("timing_weight", &MPCParameters::timingWeight);
                real("collision_weight", &MPCParameters::collisionWeight);
                real("collision_scale", &MPCParameters::collisionScale);
                real("collision_cutoff", &MPCParameters::collisionCutoff);
                real("timing_offset", &MPCParameters::timingOffset);
                real("goal_tolerance", &MPCParameters::goalTolerance);
                real("gear_switch_tolerance", &MPCParameters::gearSwitchTolerance);
                real("blocked_cusp_tolerance", &MPCParameters::blockedCuspTolerance);
                t["avoid_obstacles"] = [](const Reader &r, const YAML::Node &n, const std::string &k, MPCParameters &p)
                { p.avoidObstacles = r.flag(n, k); };
                t["yield_to_others"] = [](const Reader &r, const YAML::Node &n, const std::string &k, MPCParameters &p)
                { p.yieldToOthers = r.flag(n, k); };
                real("obstacle_clearance", &MPCParameters::obstacleClearance);
                real("yield_clearance", &MPCParameters::yieldClearance);
                whole("yield_steps", &MPCParameters::yieldSteps);
                t["hold_schedule_for_laggards"] = [](const Reader &r, const YAML::Node &n, const std::string &k,
                                                     MPCParameters &p) { p.holdScheduleForLaggards = r.flag(n, k); };
                real("schedule_hold_lag", &MPCParameters::scheduleHoldLag);
                real("schedule_hold_rate", &MPCParameters::scheduleHoldRate);
                return t;
            }();
            return table;
        }

        std::string formatNumber(double value)
        {
            std::ostringstream out;
            out << std::setprecision(17) << value;
            return out.str();
        }
    }  // namespace

    MPCParameters parseMPCParameters(const std::string &yamlText, const std::string &sourceName)
    {
        const Reader reader(sourceName);
        YAML::Node root;
        try
        {
            root = YAML::Load(yamlText);
        }
        catch (const YAML::Exception &error)
        {
            throw InputError(sourceName, "", "is not valid YAML: " + error.msg,
                             "line " + std::to_string(error.mark.line + 1));
        }
        MPCParameters parameters;
        if (!root.IsDefined() || root.IsNull())
            return parameters;
        if (!root.IsMap())
            reader.fail("", "must be a map of MPC parameters", root);
        for (const auto &item : root)
        {
            if (!item.first.IsScalar())
                reader.fail("", "keys must be names", item.first);
            const std::string key = item.first.Scalar();
            const auto setter = setters().find(key);
            if (setter == setters().end())
                reader.fail(key, "is not an MPC parameter", item.second);
            setter->second(reader, item.second, key, parameters);
        }
        if (const auto problem = parameters.findProblem())
            throw InputError(sourceName, problem->key, problem->problem, problem->value);
        return parameters;
    }

    MPCParameters loadMPCParameters(const std::string &path)
    {
        return parseMPCParameters(readInputFile(path, "an MPC parameter file"), path);
    }

    std::string mpcParametersToYaml(const MPCParameters &p)
    {
        std::ostringstream out;
        auto line = [&out](const char *key, const std::string &value) { out << key << ": " << value << "\n"; };
        line("speed", formatNumber(p.speed));
        line("rollout_count", std::to_string(p.rolloutCount));
        line("horizon_steps", std::to_string(p.horizonSteps));
        line("step_duration", formatNumber(p.stepDuration));
        line("steering_levels", std::to_string(p.steeringLevels));
        line("steering_blocks", std::to_string(p.steeringBlocks));
        line("free_steering_limit", formatNumber(p.freeSteeringLimit));
        line("push_steering_limit", formatNumber(p.pushSteeringLimit));
        line("look_ahead_distance", formatNumber(p.lookAheadDistance));
        line("push_steering_lead", formatNumber(p.pushSteeringLead));
        line("progress_window", formatNumber(p.progressWindow));
        line("sample_spacing", formatNumber(p.sampleSpacing));
        line("cross_track_model", toString(p.crossTrackModel));
        line("cross_track_weight", formatNumber(p.crossTrackWeight));
        line("timing_weight", formatNumber(p.timingWeight));
        line("collision_weight", formatNumber(p.collisionWeight));
        line("collision_scale", formatNumber(p.collisionScale));
        line("collision_cutoff", formatNumber(p.collisionCutoff));
        line("timing_offset", formatNumber(p.timingOffset));
        line("goal_tolerance", formatNumber(p.goalTolerance));
        line("gear_switch_tolerance", formatNumber(p.gearSwitchTolerance));
        line("blocked_cusp_tolerance", formatNumber(p.blockedCuspTolerance));
        line("avoid_obstacles", p.avoidObstacles ? "true" : "false");
        line("obstacle_clearance", formatNumber(p.obstacleClearance));
        line("yield_to_others", p.yieldToOthers ? "true" : "false");
        line("yield_clearance", formatNumber(p.yieldClearance));
        line("yield_steps", std::to_string(p.yieldSteps));
        line("hold_schedule_for_laggards", p.holdScheduleForLaggards ? "true" : "false");
        line("schedule_hold_lag", formatNumber(p.scheduleHoldLag));
        line("schedule_hold_rate", formatNumber(p.scheduleHoldRate));
        return out.str();
    }
}  // namespace ompl_pushr
