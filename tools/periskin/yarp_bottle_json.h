// YARP Bottles as JSON, for the `periskin yarp-*` commands' --json output: ints and floats
// as numbers, strings as strings, vocabs as {"vocab": "ok"}, blobs as {"blob": "<base64>"},
// nested lists as arrays; a Bottle is an array of its values.
#pragma once

#include <nlohmann/json.hpp>

#include "plugins/yarp/wire/bottle.h"

namespace periskin::cli {

nlohmann::json value_json(const yarp::Value& v);
nlohmann::json bottle_json(const yarp::Bottle& b);

}  // namespace periskin::cli
