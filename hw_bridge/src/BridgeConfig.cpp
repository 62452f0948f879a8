#include "ompl_pushr/hw_bridge/BridgeConfig.h"

#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/InputFile.h"
#include "ompl_pushr/io/MPCParametersYaml.h"

namespace ompl_pushr
{
    const char *toString(PoseAgeSource source)
    {
        return source == PoseAgeSource::Stamp ? "stamp" : "arrival";
    }

    namespace
    {
        /** Strict reading of one YAML map: every key must be known, every value of the right type and range. */
        class MapReader
        {
        public:
            MapReader(const YAML::Node &node, std::string source, std::string path)
                : node_(node), source_(std::move(source)), path_(std::move(path))
            {
                if (node_ && !node_.IsNull() && !node_.IsMap())
                    fail("", "must be a map", "");
            }

            std::string key(const std::string &name) const { return path_.empty() ? name : path_ + "." + name; }

            [[noreturn]] void fail(const std::string &name, const std::string &problem, const std::string &value) const
            {
                throw InputError(source_, name.empty() ? path_ : key(name), problem, value);
            }

            YAML::Node child(const std::string &name)
            {
                known_.insert(name);
                return node_ && node_.IsMap() ? node_[name] : YAML::Node(YAML::NodeType::Undefined);
            }

            void number(const std::string &name, double *value, double low, double high, bool lowOpen = false)
            {
                const YAML::Node entry = child(name);
                if (!entry)
                    return;
                double parsed = 0.0;
                if (!entry.IsScalar() || !YAML::convert<double>::decode(entry, parsed))
                    fail(name, "must be a number", text(entry));
                if (!std::isfinite(parsed) || parsed > high || (lowOpen ? parsed <= low : parsed < low))
                {
                    std::ostringstream range;
                    range << "must lie in " << (lowOpen ? "(" : "[") << low << ", " << high << "]";
                    fail(name, range.str(), entry.Scalar());
                }
                *value = parsed;
            }

            template <typename Integer>
            void integer(const std::string &name, Integer *value, Integer low, Integer high)
            {
                const YAML::Node entry = child(name);
                if (!entry)
                    return;
                long long parsed = 0;
                if (!entry.IsScalar() || !YAML::convert<long long>::decode(entry, parsed) || parsed < 0 ||
                    static_cast<unsigned long long>(parsed) < static_cast<unsigned long long>(low) ||
                    static_cast<unsigned long long>(parsed) > static_cast<unsigned long long>(high))
                    fail(name, "must be an integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]",
                         text(entry));
                *value = static_cast<Integer>(parsed);
            }

            void flag(const std::string &name, bool *value)
            {
                const YAML::Node entry = child(name);
                if (entry && (!entry.IsScalar() || !YAML::convert<bool>::decode(entry, *value)))
                    fail(name, "must be true or false", text(entry));
            }

            void topic(const std::string &name, std::string *value)
            {
                const YAML::Node entry = child(name);
                if (!entry)
                    return;
                if (!entry.IsScalar() || !isRosName(entry.Scalar()))
                    fail(name, "must be a ROS name (letters, digits, '_' and '/', not starting with a digit)",
                         text(entry));
                *value = entry.Scalar();
            }

            /** Throws on a key that no reader asked for (a typo). */
            void rejectUnknownKeys() const
            {
                if (!node_ || !node_.IsMap())
                    return;
                std::set<std::string> seen;
                for (const auto &entry : node_)
                {
                    const std::string name = entry.first.as<std::string>();
                    if (!known_.count(name))
                        fail(name, "is not a known key", "");
                    if (!seen.insert(name).second)
                        fail(name, "is given twice", "");
                }
            }

            static bool isRosName(const std::string &name)
            {
                if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])))
                    return false;
                for (char c : name)
                    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '/')
                        return false;
                return name.find("//") == std::string::npos;
            }

            static std::string text(const YAML::Node &node)
            {
                if (node.IsScalar())
                    return node.Scalar();
                YAML::Emitter out;
                out << YAML::Flow << node;
                return out.c_str();
            }

            const std::string &source() const { return source_; }

        private:
            YAML::Node node_;
            std::string source_;
            std::string path_;
            std::set<std::string> known_;
        };

        BridgeCar readCar(const YAML::Node &node, const std::string &source, const std::string &path)
        {
            MapReader reader(node, source, path);
            if (!node.IsMap())
                reader.fail("", "must be a map with at least a name", MapReader::text(node));
            BridgeCar car;
            reader.topic("name", &car.name);
            if (car.name.empty())
                reader.fail("name", "is required", "");
            if (car.name.find('/') != std::string::npos)
                reader.fail("name", "must be a plain name without '/'", car.name);
            car.poseTopic = "/" + car.name + "/car_pose";
            car.commandTopic = "/" + car.name + "/mux/ackermann_cmd_mux/input/navigation";
            reader.topic("pose_topic", &car.poseTopic);
            reader.topic("command_topic", &car.commandTopic);
            reader.number("rear_axle_offset", &car.rearAxleOffset, -1.0, 1.0);
            reader.rejectUnknownKeys();
            return car;
        }

        void readSafety(MapReader reader, BridgeSafety *safety)
        {
            reader.number("pose_timeout", &safety->poseTimeout, 0.0, 10.0, true);
            const YAML::Node age = reader.child("pose_age_from");
            if (age)
            {
                const std::string value = age.IsScalar() ? age.Scalar() : MapReader::text(age);
                if (value == "stamp")
                    safety->poseAgeFrom = PoseAgeSource::Stamp;
                else if (value == "arrival")
                    safety->poseAgeFrom = PoseAgeSource::Arrival;
                else
                    reader.fail("pose_age_from", "must be stamp or arrival", value);
            }
            reader.number("max_speed", &safety->maxSpeed, 0.0, 5.0, true);
            reader.number("max_steering", &safety->maxSteering, 0.0, 1.0, true);
            reader.flag("wait_for_start", &safety->waitForStart);
            reader.number("start_position_tolerance", &safety->startPositionTolerance, 0.0, 100.0, true);
            reader.number("start_yaw_tolerance", &safety->startYawTolerance, 0.0, M_PI, true);
            reader.number("time_slack", &safety->timeSlack, 0.0, 3600.0);
            reader.number("final_zero_duration", &safety->finalZeroDuration, 0.0, 60.0);
            reader.rejectUnknownKeys();
        }

        void readFake(MapReader reader, FakeFleetSettings *fake)
        {
            reader.number("pose_rate", &fake->poseRate, 0.0, 1000.0, true);
            reader.number("command_timeout", &fake->commandTimeout, 0.0, 10.0, true);
            reader.number("physics_rate", &fake->physicsRate, 1.0, 10000.0);
            reader.integer<unsigned>("substeps", &fake->substeps, 1u, 1000u);
            reader.integer<std::uint64_t>("seed", &fake->seed, 0, std::numeric_limits<std::int64_t>::max());
            reader.number("start_perturbation", &fake->startPerturbation, 0.0, 1.0);
            reader.number("speed_gain", &fake->actuation.speedGain, 0.0, 10.0, true);
            reader.number("steering_offset", &fake->actuation.steeringOffset, -0.5, 0.5);
            reader.rejectUnknownKeys();
        }

        void checkTopicsDistinct(const BridgeConfig &config, const MapReader &reader)
        {
            std::set<std::string> names, topics;
            const auto claim = [&](const std::string &topic, const std::string &key)
            {
                if (!topics.insert(topic).second)
                    reader.fail(key, "is used twice", topic);
            };
            for (std::size_t i = 0; i < config.cars.size(); ++i)
            {
                const std::string key = "cars[" + std::to_string(i) + "]";
                if (!names.insert(config.cars[i].name).second)
                    reader.fail(key + ".name", "names a car twice", config.cars[i].name);
                claim(config.cars[i].poseTopic, key + ".pose_topic");
                claim(config.cars[i].commandTopic, key + ".command_topic");
            }
            claim(config.estopTopic, "topics.estop");
            claim(config.startTopic, "topics.start");
            claim(config.statusTopic, "topics.status");
        }

        /** The clamps are a safety net, not a second controller: below the MPC's own range they would clip
            every command and the plan could not be followed. */
        void checkClampsCoverMpc(const BridgeConfig &config, const MapReader &reader)
        {
            if (config.safety.maxSpeed < config.mpc.speed)
                reader.fail(
                    "safety.max_speed",
                    "is below mpc.speed " + std::to_string(config.mpc.speed) + ": every command would be clipped",
                    std::to_string(config.safety.maxSpeed));
            if (config.safety.maxSteering < config.mpc.freeSteeringLimit)
                reader.fail("safety.max_steering",
                            "is below mpc.free_steering_limit " + std::to_string(config.mpc.freeSteeringLimit) +
                                ": the MPC's sharpest turns would be clipped",
                            std::to_string(config.safety.maxSteering));
        }
    }  // namespace

    BridgeConfig loadBridgeConfig(const std::string &path)
    {
        return parseBridgeConfig(readInputFile(path, "a bridge configuration file"), path);
    }

    BridgeConfig parseBridgeConfig(const std::string &yamlText, const std::string &sourceName)
    {
        YAML::Node root;
        try
        {
            root = YAML::Load(yamlText);
        }
        catch (const YAML::Exception &error)
        {
            throw InputError(sourceName, "line " + std::to_string(error.mark.line + 1), "is not valid YAML", error.msg);
        }
        MapReader reader(root, sourceName, "");
        BridgeConfig config;
        const YAML::Node cars = reader.child("cars");
        if (!cars || !cars.IsSequence() || cars.size() == 0)
            reader.fail("cars", "must list at least one car", cars ? MapReader::text(cars) : "");
        for (std::size_t i = 0; i < cars.size(); ++i)
            config.cars.push_back(readCar(cars[i], sourceName, "cars[" + std::to_string(i) + "]"));
        reader.number("rate", &config.rate, 1.0, 1000.0);
        reader.topic("frame_id", &config.frameId);
        MapReader topics(reader.child("topics"), sourceName, "topics");
        topics.topic("estop", &config.estopTopic);
        topics.topic("start", &config.startTopic);
        topics.topic("status", &config.statusTopic);
        topics.rejectUnknownKeys();
        readSafety(MapReader(reader.child("safety"), sourceName, "safety"), &config.safety);
        const YAML::Node mpc = reader.child("mpc");
        if (mpc && !mpc.IsNull())
        {
            if (!mpc.IsMap())
                reader.fail("mpc", "must be a map of MPC parameters (data/config/mpc.yaml)", MapReader::text(mpc));
            YAML::Emitter text;
            text << mpc;
            config.mpc = parseMPCParameters(text.c_str(), sourceName + " (mpc)");
        }
        reader.number("planning_time_limit", &config.planningTimeLimit, 0.0, 3600.0, true);
        readFake(MapReader(reader.child("fake_car"), sourceName, "fake_car"), &config.fake);
        reader.rejectUnknownKeys();
        checkTopicsDistinct(config, reader);
        checkClampsCoverMpc(config, reader);
        return config;
    }
}  // namespace ompl_pushr
