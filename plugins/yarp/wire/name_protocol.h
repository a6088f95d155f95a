// The legacy text name-server protocol (PROTOCOL.md §3.1) that YARP 3.12 clients use:
// one "NAME_SERVER <command>\n" per TCP connection, answered by text lines ending with
// "*** end of message\r\n" (or "[ok]\r\n" for announce).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "plugins/yarp/wire/byte_io.h"
#include "plugins/yarp/wire/contact.h"
#include "plugins/yarp/wire/limits.h"

namespace periskin::yarp {

constexpr const char* kNameServerEnd = "*** end of message";

// --- client side ---
/// "NAME_SERVER <command>\n" (what NameClient::send writes as one raw write).
Bytes encode_name_command(const std::string& command);
/// The name_ser carrier form YARP uses for register and set: "NAME_SERVER <command>\r\n".
Bytes encode_name_command_crlf(const std::string& command);
std::string name_query_command(const std::string& port);
/// "register PORT CARRIER HOST N"; carrier/host "..." and port -1 let the server choose.
std::string name_register_command(const std::string& port, const std::string& carrier = "...",
                                  const std::string& host = "...", int tcp_port = -1);
std::string name_unregister_command(const std::string& port);

/// Reads reply lines up to and including the one starting with "***" or "["; returns
/// them without line ends (the end line included).
std::vector<std::string> read_name_reply(ByteSource& src, const DecodeLimits& limits = {});

// --- both sides ---
/// "registration name PORT ip IP port N type CARRIER"
std::string format_registration(const Contact& c);
/// Parses a registration line; nullopt when the line is not one.
std::optional<Contact> parse_registration(std::string_view line);

// --- server side ---
/// Reads one command after the 8 magic bytes "NAME_SER": expects "VER " then the command
/// line. Returns the command's words. Throws WireError on anything else.
std::vector<std::string> read_name_command(ByteSource& src, const DecodeLimits& limits = {});
/// Splits on spaces and tabs.
std::vector<std::string> split_words(std::string_view line);

}  // namespace periskin::yarp
