#include "plugins/yarp/adapter/behaviour_command.h"

namespace periskin::yarp {
namespace {

std::string word(const Bottle& b, std::size_t i) {
  if (i >= b.size()) return {};
  if (b[i].is_string()) return b[i].as_string();
  if (b[i].is_vocab()) return b[i].as_vocab();
  return {};
}

Bottle reply(const char* status, const std::string& text) {
  Bottle r;
  r.add_vocab32(status).add_string(text);
  return r;
}

}  // namespace

std::optional<std::string> normalize_behaviour(const std::string& w) {
  if (w == "avoid" || w == "avoidance") return std::string("avoid");
  if (w == "reach" || w == "reaching" || w == "catching" || w == "catch") return std::string("reach");
  if (w == "off" || w == "stop") return std::string("off");
  return std::nullopt;
}

BehaviourRequest handle_behaviour_command(const Bottle& request, const std::string& current) {
  BehaviourRequest r;
  const std::string cmd = word(request, 0);
  const std::string what = word(request, 1);
  const bool is_behaviour = what == "behaviour" || what == "behavior";
  if (cmd == "help") {
    r.reply = reply("ok", "set behaviour avoid|reach|off; get behaviour; learning on|off; reset [part]; clear [part]; help");
  } else if (cmd == "learning" && request.size() == 2 && (what == "on" || what == "off")) {
    r.learner_action = "learning_" + what;
    r.reply = reply("ok", *r.learner_action);
  } else if ((cmd == "reset" || cmd == "clear") && request.size() <= 2 &&
             (request.size() == 1 || !what.empty())) {
    r.learner_action = cmd == "reset" ? "reset" : "clear_buffers";
    r.learner_part = what;
    r.reply = reply("ok", *r.learner_action);
  } else if (cmd == "get" && is_behaviour && request.size() == 2) {
    r.reply = reply("ok", current);
  } else if (cmd == "set" && is_behaviour && request.size() == 3) {
    if (auto b = normalize_behaviour(word(request, 2))) {
      r.set = *b;
      r.reply = reply("ok", *b);
    } else {
      r.reply = reply("fail", "unknown behaviour (expected avoid, reach or off)");
    }
  } else {
    r.reply = reply("fail", "unknown command (try: help)");
  }
  return r;
}

}  // namespace periskin::yarp
