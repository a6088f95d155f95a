// Registry of message types by name, so that tools which only know a type's name (the
// replayer reading a recording) can create a typed topic. Built-in messages register in
// message_types.cpp; a plugin that defines its own message type registers it with
// PERISKIN_BUS_MESSAGE(Type) in one of its .cpp files.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "engine/bus/topic.h"

namespace periskin::bus {

using TopicFactory = std::function<std::unique_ptr<TopicBase>(const std::string& name)>;

/// type name -> factory; register_message_type<M>() adds one.
std::map<std::string, TopicFactory>& message_types();

template <class M>
bool register_message_type() {
  message_types()[M::kType] = [](const std::string& name) {
    return std::unique_ptr<TopicBase>(new Topic<M>(name));
  };
  return true;
}

}  // namespace periskin::bus

#define PERISKIN_BUS_MESSAGE_CAT_(a, b) a##b
#define PERISKIN_BUS_MESSAGE_CAT(a, b) PERISKIN_BUS_MESSAGE_CAT_(a, b)
#define PERISKIN_BUS_MESSAGE(Type)                                              \
  static const bool PERISKIN_BUS_MESSAGE_CAT(periskin_bus_msg_, __LINE__) = \
      ::periskin::bus::register_message_type<Type>()
