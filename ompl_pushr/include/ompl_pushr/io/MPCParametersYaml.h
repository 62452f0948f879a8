#ifndef OMPL_PUSHR_IO_MPC_PARAMETERS_YAML_H
#define OMPL_PUSHR_IO_MPC_PARAMETERS_YAML_H

#include <string>

#include "ompl_pushr/control/MPCParameters.h"

namespace ompl_pushr
{
    /** \brief Reads TrackingMPC parameters from a YAML file (see parseMPCParameters()). Throws InputError
        naming the file if it cannot be read or holds an unusable value. The bundled
        data/config/mpc.yaml spells out every key with its default. */
    MPCParameters loadMPCParameters(const std::string &path);

    /** \brief Parses MPC parameters from YAML text: a map whose keys are the snake_case names of the
        MPCParameters members (`cross_track_weight: 200`, `footprint: {front: 0.4, back: 0.1, half_width:
        0.175}`, `cross_track_model: path | reference_line`, ...). Every key is optional and defaults to
        MPCParameters{}; an empty document gives the defaults. Unknown keys (typos), wrong types, NaN or
        infinite numbers and values MPCParameters::findProblem() rejects throw InputError with the key
        and \e sourceName. */
    MPCParameters parseMPCParameters(const std::string &yamlText, const std::string &sourceName);

    /** \brief The parameters as YAML that parseMPCParameters() reads back to the same values. */
    std::string mpcParametersToYaml(const MPCParameters &parameters);
}  // namespace ompl_pushr

#endif
