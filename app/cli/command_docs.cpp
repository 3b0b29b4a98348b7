// Man page and bash completion writers (see command_docs.h).
#include "app/cli/command_docs.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <sstream>

#include "app/cli/exit_codes.h"

namespace mocap::app {
namespace {

// Appends `word` to a `separator`-joined list.
void join(std::string& list, std::string_view separator, std::string_view word) {
  if (!list.empty()) list += separator;
  list += word;
}

// roff: a leading '.' or '\'' would be a request, '\' an escape, '-' a hyphen.
std::string roff(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '\\')
      out += "\\e";
    else if (c == '-')
      out += "\\-";
    else
      out += c;
  }
  if (!out.empty() && (out[0] == '.' || out[0] == '\'')) out.insert(0, "\\&");
  return out;
}

std::string bash_word(std::string_view text) {
  std::string out;
  for (char c : text)
    if (std::isalnum(static_cast<unsigned char>(c)) ||
        std::string_view("-_.:,+/@=").find(c) != std::string_view::npos)
      out += c;
  return out;
}

}  // namespace

bool mentions_path(std::string_view help, std::string_view value) {
  for (std::string_view word : {".bvh", ".png", ".csv", ".mp4", "OUT", "FILE", "PATH"})
    if (help.find(word) != std::string_view::npos || value.find(word) != std::string_view::npos)
      return true;
  return false;
}

std::string man_page(const CommandDoc& doc, std::string_view version) {
  std::ostringstream m;
  m << ".\\\" Generated from " << doc.program << "'s options table; do not edit.\n";
  m << ".TH " << roff(doc.program) << " 1 \"\" \"" << roff(doc.program) << " " << version
    << "\" \"User Commands\"\n";
  m << ".SH NAME\n" << roff(doc.program) << " \\- " << roff(doc.summary) << "\n";
  m << ".SH SYNOPSIS\n.B " << roff(doc.program) << "\n" << roff(doc.synopsis) << "\n";
  m << ".SH DESCRIPTION\n";
  std::istringstream paragraphs(doc.description);
  for (std::string line; std::getline(paragraphs, line);)
    m << (line.empty() ? ".PP" : roff(line)) << "\n";
  m << ".SH OPTIONS\n";
  for (const DocOption& o : doc.options) {
    m << ".TP\n";
    if (!o.positional.empty()) {
      m << ".I " << roff(o.positional) << "\n";
    } else {
      std::string head;
      for (const std::string& f : o.flags) join(head, ", ", "\\fB" + roff(f) + "\\fR");
      if (!o.value_name.empty()) head += " \\fI" + roff(o.value_name) + "\\fR";
      m << head << "\n";
    }
    m << roff(o.help);
    if (!o.range.empty() && o.help.find(o.range) == std::string::npos)
      m << " (" << roff(o.range) << ")";
    std::string choices;
    for (const std::string& c : o.choices) join(choices, "|", c);
    if (!choices.empty() && o.help.find(choices) == std::string::npos)
      m << " (" << roff(choices) << ")";
    m << "\n";
  }
  if (!doc.examples.empty()) {
    m << ".SH EXAMPLES\n";
    for (const auto& [command, what] : doc.examples)
      m << ".TP\n.B " << roff(command) << "\n" << roff(what) << "\n";
  }
  m << ".SH EXIT STATUS\n";
  for (const ExitCode& e : kExitCodes)
    if (doc.interruptible || e.code != kExitInterrupted)
      m << ".TP\n.B " << e.code << "\n" << roff(e.meaning) << "\n";
  if (!doc.files.empty()) m << ".SH FILES\n" << roff(doc.files) << "\n";
  return m.str();
}

std::string bash_completion(const CommandDoc& doc) {
  std::string fn = "_" + doc.program;
  for (char& c : fn)
    if (c == '-') c = '_';
  std::ostringstream b;
  b << "# bash completion for " << doc.program << "; generated from its options table.\n";
  b << fn << "() {\n  local cur prev\n  cur=\"${COMP_WORDS[COMP_CWORD]}\"\n"
    << "  prev=\"${COMP_WORDS[COMP_CWORD-1]}\"\n  case \"$prev\" in\n";
  for (const DocOption& o : doc.options) {
    if (o.positional.empty() && !o.value_name.empty() && (!o.choices.empty() || o.takes_path)) {
      std::string names;
      for (const std::string& f : o.flags) join(names, "|", bash_word(f));
      b << "    " << names << ")\n      ";
      if (!o.choices.empty()) {
        std::string words;
        for (const std::string& c : o.choices) join(words, " ", bash_word(c));
        b << "COMPREPLY=($(compgen -W \"" << words << "\" -- \"$cur\"))";
      } else {
        b << "COMPREPLY=($(compgen -f -- \"$cur\"))";
      }
      b << "\n      return ;;\n";
    } else if (o.positional.empty() && !o.value_name.empty()) {
      std::string names;
      for (const std::string& f : o.flags) join(names, "|", bash_word(f));
      b << "    " << names << ")\n      return ;;\n";  // a number or a name: nothing to offer
    }
  }
  b << "  esac\n  if [[ \"$cur\" == -* ]]; then\n    COMPREPLY=($(compgen -W \"";
  std::string all;
  for (const DocOption& o : doc.options)
    for (const std::string& f : o.flags) join(all, " ", bash_word(f));
  b << all << "\" -- \"$cur\"))\n    return\n  fi\n";
  b << "  COMPREPLY=($(compgen -f -X '!*.@(bvh|BVH)' -- \"$cur\") $(compgen -d -- \"$cur\"))\n";
  b << "}\nshopt -s extglob\ncomplete -o filenames "
    << "-F " << fn << " " << doc.program << "\n";
  return b.str();
}

std::vector<DocOption> doc_options_of(const CLI::App& cli) {
  std::vector<DocOption> out;
  for (const CLI::Option* opt : cli.get_options()) {
    if (opt->get_group().empty()) continue;  // hidden
    DocOption d;
    d.help = opt->get_description();
    if (opt->get_positional()) {
      d.positional = opt->get_name(true);
      d.takes_path = true;
    } else {
      for (const std::string& s : opt->get_snames()) d.flags.push_back("-" + s);
      for (const std::string& l : opt->get_lnames()) d.flags.push_back("--" + l);
      for (const std::string& f : opt->get_fnames())
        if (f.rfind("no-", 0) == 0 &&
            std::find(d.flags.begin(), d.flags.end(), "--" + f) == d.flags.end())
          d.flags.push_back("--" + f);
    }
    if (opt->get_type_size_max() > 0 && !opt->get_positional()) {
      const std::string type = opt->get_type_name();
      const auto brace = type.find(":{");
      d.value_name = type.substr(0, type.find(':'));
      if (brace != std::string::npos) {
        std::string list = type.substr(brace + 2, type.find('}', brace) - brace - 2);
        std::stringstream items(list);
        for (std::string item; std::getline(items, item, ',');) d.choices.push_back(item);
      }
      d.takes_path = d.choices.empty() && mentions_path(d.help, d.value_name);
    }
    out.push_back(std::move(d));
  }
  return out;
}

bool print_docs_if_asked(int argc, char** argv, const CommandDoc& doc) {
  if (argc != 2) return false;
  const std::string_view arg = argv[1];
  if (arg != "--print-man-page" && arg != "--print-bash-completion" && arg != "--print-exit-codes")
    return false;
  const std::string text = arg == "--print-man-page"          ? man_page(doc, MOCAP_VERSION)
                           : arg == "--print-bash-completion" ? bash_completion(doc)
                                                              : exit_codes_list();
  std::fwrite(text.data(), 1, text.size(), stdout);
  return true;
}

int parse_error_exit(const CLI::App& cli, const CLI::Error& e) {
  const int code = cli.exit(e, std::cout, std::cerr);  // --help or CLI11's one-line message
  return code == 0 ? kExitDone : kExitUsage;
}

}  // namespace mocap::app
