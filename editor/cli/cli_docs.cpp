// SPDX-License-Identifier: MIT
// fxplorer(1) and the bash completion from the CLI11 definitions (cli_docs.h). Only what CLI11
// knows goes in: names, descriptions, type names, choices, defaults and footers; the sections
// every command shares (exit status, environment, files) are written once here.
#include "cli_docs.h"

#include <algorithm>
#include <iostream>
#include <sstream>
#include <string_view>
#include <vector>

namespace fx::cli {
namespace {

// Roff: a backslash is \e, a minus is \- (so it stays an ASCII hyphen-minus that can be copied and
// searched), and a line that starts with . or ' gets \& so it is not taken as a request.
std::string roff(std::string_view text) {
  std::string out;
  bool line_start = true;
  for (char c : text) {
    if (line_start && (c == '.' || c == '\'')) out += "\\&";
    line_start = c == '\n';
    if (c == '\\') out += "\\e";
    else if (c == '-') out += "\\-";
    else out += c;
  }
  return out;
}

// The commands in the order they were registered (CLI11 keeps it), the hidden ones left out.
std::vector<const CLI::App*> commands(const CLI::App& app) {
  return app.get_subcommands([](const CLI::App* sub) { return !sub->get_group().empty(); });
}

std::vector<const CLI::Option*> visible_options(const CLI::App& app, bool positional) {
  return app.get_options([positional](const CLI::Option* o) {
    if (o->get_group().empty()) return false;  // hidden
    return positional ? o->get_positional() && !o->nonpositional() : o->nonpositional();
  });
}

// "TEXT:{glsl,shadertoy}" -> {"glsl", "shadertoy"}: the choices CLI::IsMember lists.
std::vector<std::string> choices(const CLI::Option& o) {
  const std::string type = o.get_type_name();
  const size_t open = type.find('{'), close = type.rfind('}');
  std::vector<std::string> out;
  if (open == std::string::npos || close == std::string::npos || close < open) return out;
  std::stringstream items(type.substr(open + 1, close - open - 1));
  for (std::string item; std::getline(items, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// The type name without the choices: "GRAPH.json", "WxH", "" for a flag.
std::string plain_type(const CLI::Option& o) {
  std::string type = o.get_type_name();
  if (const size_t colon = type.find(':'); colon != std::string::npos) type.resize(colon);
  return o.get_expected_max() == 0 ? std::string() : type;
}

std::string option_names(const CLI::Option& o) {
  std::string out;
  for (const std::string& s : o.get_snames()) out += (out.empty() ? "" : ", ") + ("\\fB\\-" + roff(s) + "\\fR");
  for (const std::string& l : o.get_lnames()) out += (out.empty() ? "" : ", ") + ("\\fB\\-\\-" + roff(l) + "\\fR");
  return out;
}

void write_option(std::ostream& out, const CLI::Option& o) {
  out << ".TP\n";
  if (o.get_positional()) out << "\\fI" << roff(o.get_name(true)) << "\\fR";
  else out << option_names(o);
  const std::string type = plain_type(o);
  if (!type.empty() && o.nonpositional()) out << " \\fI" << roff(type) << "\\fR";
  if (!type.empty() && o.get_positional()) out << " (" << roff(type) << ")";
  std::string description = roff(o.get_description());
  if (!description.empty() && description.back() != '.') description += '.';  // sentences follow
  out << '\n' << description;
  if (const auto c = choices(o); !c.empty()) {
    out << " One of:";
    for (const std::string& item : c) out << ' ' << roff(item);
    out << '.';
  }
  if (!o.get_default_str().empty()) out << " Default: " << roff(o.get_default_str()) << '.';
  if (!o.get_envname().empty()) out << " Also $" << roff(o.get_envname()) << '.';
  out << '\n';
}

std::string synopsis(const CLI::App& cmd) {
  std::string out = "\\fBfxplorer " + roff(cmd.get_name()) + "\\fR";
  if (!visible_options(cmd, false).empty()) out += " [\\fIOPTIONS\\fR]";
  for (const CLI::Option* p : visible_options(cmd, true)) {
    const std::string name = "\\fI" + roff(p->get_name(true)) + "\\fR";
    const bool many = p->get_expected_max() > 1;
    out += p->get_required() ? " " + name : " [" + name + "]";
    if (many) out += "...";
  }
  return out;
}

// Completion: what a type name asks for, as words: "json", "json png" for GRAPH.json|IMAGE.png,
// "dir", "file", or "" = nothing to offer (a number, a size, free text).
std::string file_kind(const std::string& type) {
  std::string kinds;
  std::stringstream parts(type);
  for (std::string part; std::getline(parts, part, '|');) {
    std::string kind;
    if (part.find("DIR") != std::string::npos) kind = "dir";
    else if (const size_t dot = part.rfind('.'); dot != std::string::npos && dot + 1 < part.size())
      kind = part.substr(dot + 1);
    else if (part == "FILE" || part == "[FILE]") kind = "file";
    if (!kind.empty()) kinds += (kinds.empty() ? "" : " ") + kind;
  }
  return kinds;
}

std::string join(const std::vector<std::string>& items, const char* separator = " ") {
  std::string out;
  for (const std::string& w : items) out += (out.empty() ? "" : separator) + w;
  return out;
}

// "'render -o'|'render --output'": the bash case patterns of an option's names after its command.
std::string case_patterns(const CLI::App& cmd, const CLI::Option& o) {
  std::vector<std::string> patterns;
  for (const std::string& s : o.get_snames()) patterns.push_back("'" + cmd.get_name() + " -" + s + "'");
  for (const std::string& l : o.get_lnames()) patterns.push_back("'" + cmd.get_name() + " --" + l + "'");
  return join(patterns, "|");
}

}  // namespace

std::string man_page(const CLI::App& app, const ManPageInfo& info) {
  std::ostringstream out;
  out << ".\\\" The fxplorer manual page, written by `fxplorer-gl --man-page` from the command line's\n"
         ".\\\" own definitions (editor/cli/cli_docs.cpp). SPDX-License-Identifier: MIT\n";
  out << ".TH FXPLORER 1 \"" << roff(info.date) << "\" \"fxplorer " << roff(info.version) << "\" \"User Commands\"\n";
  out << ".SH NAME\nfxplorer \\- a node\\-graph fractal composer\n";
  out << ".SH SYNOPSIS\n.B fxplorer\n.I COMMAND\n[\\fIOPTIONS\\fR] [\\fIARGUMENTS\\fR]\n.br\n"
         ".B fxplorer\n\\fB\\-\\-help\\fR | \\fB\\-\\-version\\fR\n";
  out << ".SH DESCRIPTION\n" << roff(app.get_description()) << '\n';
  out << ".PP\nA graph file is JSON (\"format\": \"fxplorer\\-graph\"): fractal, fold, shading and effect nodes, "
         "their parameters and links. Renders in PNG and EXR carry the graph they show, so a picture opens as its "
         "graph again (\\fBfxplorer view picture.png\\fR, \\fBfxplorer extract\\fR).\n";
  out << ".PP\nEvery command reads its input fully and checks it before it writes anything. Bad input is reported in "
         "one line per problem that names the file, the node and the field, and the command exits with status 2 "
         "leaving every output untouched. Outputs are written atomically: a failed write keeps the old file.\n";
  out << ".SH GLOBAL OPTIONS\n";
  for (const CLI::Option* o : visible_options(app, false)) write_option(out, *o);
  out << ".SH COMMANDS\n";
  for (const CLI::App* cmd : commands(app)) {
    out << ".SS \"fxplorer " << roff(cmd->get_name()) << "\"\n";
    out << synopsis(*cmd) << "\n.PP\n" << roff(cmd->get_description()) << ".\n";
    for (const CLI::Option* p : visible_options(*cmd, true)) write_option(out, *p);
    for (const CLI::Option* o : visible_options(*cmd, false)) write_option(out, *o);
    if (const std::string footer = cmd->get_footer(); !footer.empty()) {
      out << ".PP\n";
      std::string text = footer;
      while (!text.empty() && text.back() == '\n') text.pop_back();
      out << roff(text) << '\n';
    }
  }
  out << ".SH EXIT STATUS\n"
         ".TP\n0\nSuccess.\n"
         ".TP\n1\nA failure while working: no GL device, a full disk, a shader the driver refused, a render whose "
         "loops were cut short by their guard.\n"
         ".TP\n2\nBad input: a graph, node file, image or option that cannot be used. Nothing was written.\n";
  out << ".SH ENVIRONMENT\n"
         ".TP\nFXPLORER_NODES\nExtra node folders, separated by colons (as \\fB\\-\\-nodes\\fR).\n"
         ".TP\nFXPLORER_CACHE_DIR\nThe shader validation cache (default $XDG_CACHE_HOME/fxplorer); empty turns it "
         "off.\n"
         ".TP\nFXPLORER_FONT\nThe viewer's user-interface font (a TrueType file; default DejaVu Sans).\n"
         ".TP\nXDG_CONFIG_HOME, XDG_STATE_HOME, XDG_DATA_HOME, XDG_CACHE_HOME\nWhere the viewer keeps its settings "
         "and recent files, crash recovery files, the user's graphs, and thumbnails.\n";
  out << ".SH FILES\n"
         ".TP\n/usr/share/fxplorer/graphs\nThe example graphs (read-only: the viewer opens them as templates, and Save "
         "As suggests $XDG_DATA_HOME/fxplorer/graphs).\n"
         ".TP\n/usr/share/fxplorer/nodes\nThe node library's source files, for reading and for writing nodes of your "
         "own (the program carries them built in).\n"
         ".TP\n/usr/share/doc/fxplorer\nThe guides: the graph format, nodes, groups, the viewer, rendering.\n";
  out << ".SH SEE ALSO\n\\fBglslangValidator\\fR(1), \\fBffmpeg\\fR(1)\n";
  return out.str();
}

std::string bash_completion(const CLI::App& app) {
  std::ostringstream out;
  std::vector<std::string> names;
  for (const CLI::App* cmd : commands(app)) names.push_back(cmd->get_name());
  std::vector<std::string> globals;
  for (const CLI::Option* o : visible_options(app, false))
    for (const std::string& l : o->get_lnames()) globals.push_back("--" + l);
  out << "# bash completion for fxplorer, written by `fxplorer-gl --bash-completion` from the command\n"
         "# line's own definitions (editor/cli/cli_docs.cpp). SPDX-License-Identifier: MIT\n\n";
  out << "_fxplorer_files() {  # $1: extensions (\"json png\"), dir, file, or empty for nothing\n"
         "  local IFS=$'\\n' kind\n"
         "  [ -z \"$1\" ] && return 0\n"
         "  COMPREPLY=($(compgen -d -- \"$cur\"))\n"
         "  for kind in ${1// /$'\\n'}; do\n"
         "    case \"$kind\" in\n"
         "      dir) ;;\n"
         "      file) COMPREPLY+=($(compgen -f -- \"$cur\")) ;;\n"
         "      *) COMPREPLY+=($(compgen -f -X \"!*.$kind\" -- \"$cur\")) ;;\n"
         "    esac\n"
         "  done\n"
         "  [ ${#COMPREPLY[@]} -gt 0 ] && compopt -o filenames 2>/dev/null\n"
         "  return 0\n"
         "}\n\n";
  out << "_fxplorer() {\n"
         "  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]} cmd='' i npos=0\n"
         "  COMPREPLY=()\n"
         "  # The command is the first word that names one; positionals are counted after it.\n"
         "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
         "    local w=${COMP_WORDS[i]}\n"
         "    if [ -z \"$cmd\" ]; then\n"
         "      case \"$w\" in "
      << join(names, "|")
      << ") cmd=$w ;; esac\n"
         "    elif [[ $w != -* ]] && ! _fxplorer_takes_value \"$cmd\" \"${COMP_WORDS[i-1]}\"; then\n"
         "      npos=$((npos + 1))\n"
         "    fi\n"
         "  done\n"
         "  if [ -z \"$cmd\" ]; then\n"
         "    case \"$prev\" in --nodes) _fxplorer_files dir; return 0 ;; esac\n"
         "    COMPREPLY=($(compgen -W \""
      << join(names) << ' ' << join(globals)
      << " --help --version\" -- \"$cur\"))\n"
         "    return 0\n"
         "  fi\n"
         "  # An option's value: its choices, or files of its type.\n"
         "  case \"$cmd $prev\" in\n";
  for (const CLI::App* cmd : commands(app))
    for (const CLI::Option* o : visible_options(*cmd, false)) {
      if (o->get_expected_max() == 0) continue;
      const auto c = choices(*o);
      const std::string kind = file_kind(plain_type(*o));
      const std::string patterns = case_patterns(*cmd, *o);
      if (!c.empty())
        out << "    " << patterns << ") COMPREPLY=($(compgen -W \"" << join(c) << "\" -- \"$cur\")); return 0 ;;\n";
      else out << "    " << patterns << ") _fxplorer_files '" << kind << "'; return 0 ;;\n";
    }
  out << "  esac\n"
         "  case \"$cmd\" in\n";
  for (const CLI::App* cmd : commands(app)) {
    std::vector<std::string> opts{"--help"};
    for (const CLI::Option* o : visible_options(*cmd, false))
      for (const std::string& l : o->get_lnames()) opts.push_back("--" + l);
    std::vector<std::string> kinds;  // the last one stands for every later word (tidy a.json b.json)
    for (const CLI::Option* p : visible_options(*cmd, true)) kinds.push_back(file_kind(plain_type(*p)));
    out << "    " << cmd->get_name() << ")\n"
        << "      if [[ $cur == -* ]]; then COMPREPLY=($(compgen -W \"" << join(opts)
        << "\" -- \"$cur\")); return 0; fi\n";
    if (!kinds.empty()) {
      out << "      case $npos in\n";
      for (size_t k = 0; k < kinds.size(); ++k) {
        const bool last = k + 1 == kinds.size();
        out << "        " << (last ? "*" : std::to_string(k)) << ") _fxplorer_files '" << kinds[k] << "' ;;\n";
      }
      out << "      esac\n";
    }
    out << "      ;;\n";
  }
  out << "  esac\n"
         "  return 0\n"
         "}\n\n";
  // Which options take a value, so a value is not counted as a positional argument.
  out << "_fxplorer_takes_value() {  # $1 the command, $2 the word before\n"
         "  case \"$1 $2\" in\n";
  std::vector<std::string> takes;
  for (const CLI::App* cmd : commands(app))
    for (const CLI::Option* o : visible_options(*cmd, false))
      if (o->get_expected_max() > 0) takes.push_back(case_patterns(*cmd, *o));
  if (!takes.empty()) out << "    " << join(takes, "|") << ") return 0 ;;\n";
  out << "  esac\n"
         "  return 1\n"
         "}\n\n"
         "complete -F _fxplorer fxplorer\n";
  return out.str();
}

bool print_cli_docs_if_asked(int argc, char** argv, const CLI::App& app, const ManPageInfo& info) {
  if (argc != 2) return false;
  const std::string_view flag = argv[1];
  if (flag == "--man-page") std::cout << man_page(app, info);
  else if (flag == "--bash-completion") std::cout << bash_completion(app);
  else return false;
  std::cout.flush();
  return true;
}

}  // namespace fx::cli
