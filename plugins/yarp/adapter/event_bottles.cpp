#include "plugins/yarp/adapter/event_bottles.h"

#include <cmath>

namespace periskin::yarp {
namespace {

Value vec3(const Vec3& v) {
  Bottle b;
  b.add_float64(v.x()).add_float64(v.y()).add_float64(v.z());
  return Value::list(std::move(b));
}

bool is_number(const Value& v) { return v.is_int() || v.is_float(); }

/// A list of exactly 3 numbers.
bool read_vec3(const Value& v, Vec3& out) {
  if (!v.is_list() || v.as_list().size() != 3) return false;
  const Bottle& b = v.as_list();
  for (int i = 0; i < 3; ++i) {
    if (!is_number(b[i]) || !std::isfinite(b[i].as_double())) return false;
    out[i] = b[i].as_double();
  }
  return true;
}

bool finite_number(const Value& v, double& out) {
  if (!is_number(v)) return false;
  out = v.as_double();
  return std::isfinite(out);
}

}  // namespace

void append_skin_events(Bottle& out, const IcubSkinPart& part, const msgs::SkinContacts& contacts,
                        int& next_id) {
  for (const auto& c : contacts.contacts) {
    Bottle e;
    Bottle head;
    head.add_int32(next_id++).add_int32(part.body_part).add_int32(part.link).add_int32(part.skin_part);
    e.add(Value::list(std::move(head)));
    e.add(vec3(c.cop_P));
    e.add(vec3(-c.force * c.normal_P));  // the force on the skin, against the outward normal
    e.add(vec3(Vec3::Zero()));           // moment (not estimated)
    e.add(vec3(c.geo_center_P));
    e.add(vec3(c.normal_P));
    Bottle taxels;
    for (int t : c.taxels) taxels.add_int32(t);
    e.add(Value::list(std::move(taxels)));
    e.add_float64(c.pressure);
    out.add(Value::list(std::move(e)));
  }
}

DecodedSkinEvents decode_skin_events(const Bottle& b) {
  DecodedSkinEvents d;
  for (const auto& item : b) {
    if (!item.is_list() || item.as_list().size() != 8) {
      ++d.skipped;
      continue;
    }
    const Bottle& e = item.as_list();
    if (!e[0].is_list() || e[0].as_list().size() != 4 || !e[0].as_list()[3].is_int() ||
        !e[6].is_list()) {
      ++d.skipped;
      continue;
    }
    const auto part = find_skin_part(static_cast<int>(e[0].as_list()[3].as_int()));
    msgs::SkinContact c;
    Vec3 force, mu;
    bool ok = part && read_vec3(e[1], c.cop_P) && read_vec3(e[2], force) && read_vec3(e[3], mu) &&
              read_vec3(e[4], c.geo_center_P) && read_vec3(e[5], c.normal_P) &&
              finite_number(e[7], c.pressure);
    for (const auto& t : e[6].as_list()) {
      if (!t.is_int() || t.as_int() < 0 || t.as_int() > 100000) ok = false;
      else c.taxels.push_back(static_cast<int>(t.as_int()));
    }
    if (!ok) {
      ++d.skipped;
      continue;
    }
    c.force = force.norm();
    msgs::SkinContacts* target = nullptr;
    for (auto& p : d.parts) {
      if (p.part == part->port_name) target = &p;
    }
    if (!target) {
      d.parts.emplace_back();
      target = &d.parts.back();
      target->part = part->port_name;
    }
    target->contacts.push_back(std::move(c));
  }
  return d;
}

DecodedStimuli decode_stimuli(const Bottle& b) {
  DecodedStimuli d;
  for (const auto& item : b) {
    if (!item.is_list() || item.as_list().size() < 8 || item.as_list().size() > 9) {
      ++d.skipped;
      continue;
    }
    const Bottle& e = item.as_list();
    StimulusEvent s;
    bool ok = e[7].is_string();
    for (int i = 0; i < 3 && ok; ++i) ok = finite_number(e[i], s.p_R[i]) && finite_number(e[i + 3], s.v_R[i]);
    ok = ok && finite_number(e[6], s.radius);
    if (ok && e.size() == 9) ok = finite_number(e[8], s.threat);
    if (!ok) {
      ++d.skipped;
      continue;
    }
    s.source = e[7].as_string();
    d.events.push_back(std::move(s));
  }
  return d;
}

Bottle encode_stimuli(const std::vector<StimulusEvent>& events) {
  Bottle b;
  for (const auto& s : events) {
    Bottle e;
    for (int i = 0; i < 3; ++i) e.add_float64(s.p_R[i]);
    for (int i = 0; i < 3; ++i) e.add_float64(s.v_R[i]);
    e.add_float64(s.radius).add_string(s.source).add_float64(s.threat);
    b.add(Value::list(std::move(e)));
  }
  return b;
}

Bottle encode_aggreg(const std::vector<AggregEvent>& events) {
  Bottle b;
  for (const auto& a : events) {
    Bottle e;
    e.add_int32(a.part.skin_part);
    for (const Vec3* v : {&a.p_F, &a.n_F, &a.p_R, &a.n_R}) {
      for (int i = 0; i < 3; ++i) e.add_float64((*v)[i]);
    }
    e.add_float64(a.activation).add_string(a.part.short_name);
    b.add(Value::list(std::move(e)));
  }
  return b;
}

DecodedAggreg decode_aggreg(const Bottle& b) {
  DecodedAggreg d;
  for (const auto& item : b) {
    if (!item.is_list() || item.as_list().size() != 15) {
      ++d.skipped;
      continue;
    }
    const Bottle& e = item.as_list();
    auto part = e[0].is_int() ? find_skin_part(static_cast<int>(e[0].as_int())) : std::nullopt;
    AggregEvent a;
    bool ok = part.has_value() && e[14].is_string();
    Vec3* vs[] = {&a.p_F, &a.n_F, &a.p_R, &a.n_R};
    for (int k = 0; k < 4 && ok; ++k) {
      for (int i = 0; i < 3 && ok; ++i) ok = finite_number(e[1 + 3 * k + i], (*vs[k])[i]);
    }
    ok = ok && finite_number(e[13], a.activation);
    if (!ok) {
      ++d.skipped;
      continue;
    }
    a.part = *part;
    d.events.push_back(std::move(a));
  }
  return d;
}

}  // namespace periskin::yarp
