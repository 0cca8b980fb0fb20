// Physics laws as plugins selected by name in an input file (as ASPECT's plugin registries
// or LAMMPS styles). A law registers itself with one line at the end of its .cc file,
//   PSCREEP_REGISTER_RATE_LAW(MyLaw, "my law", "one-line description")
// (or PSCREEP_REGISTER_CONTACT_LAW); the class provides
//   static void declare_parameters(dealii::ParameterHandler &prm);   // inside its section
//   static std::unique_ptr<Base> create(dealii::ParameterHandler &prm);
// The section's `Model` entry chooses the law. Laws in laws/ are linked whole (CMake), so a
// new law is one .h/.cc pair there and no other file changes.
#pragma once

#include "input_error.h"

#include <deal.II/base/parameter_handler.h>

#include <map>
#include <memory>
#include <string>

namespace pscreep
{
  template <class Base>
  class PluginRegistry
  {
  public:
    using Declare = void (*)(dealii::ParameterHandler &);
    using Create = std::unique_ptr<Base> (*)(dealii::ParameterHandler &);
    struct Entry
    {
      std::string description;
      Declare declare;
      Create create;
    };

    /// The one registry of this kind of law (constructed on first use, so registrations
    /// from static initialisers in any order are safe).
    static PluginRegistry &instance()
    {
      static PluginRegistry registry;
      return registry;
    }

    bool add(const std::string &name, const std::string &description, Declare declare, Create create)
    {
      entries_[name] = Entry{description, declare, create};
      return true;
    }

    /// Declares `Model` (default `default_name`) and every law's parameters in `section`.
    void declare_parameters(dealii::ParameterHandler &prm, const std::string &section,
                            const std::string &default_name) const
    {
      std::string names, doc;
      for (const auto &[name, e] : entries_)
        {
          names += (names.empty() ? "" : "|") + name;
          doc += " " + name + ": " + e.description + ".";
        }
      prm.enter_subsection(section);
      prm.declare_entry("Model", default_name, dealii::Patterns::Selection(names), "[-] The law." + doc);
      for (const auto &entry : entries_) entry.second.declare(prm);
      prm.leave_subsection();
    }

    /// The law that `section/Model` names, built from its parameters.
    std::unique_ptr<Base> create(dealii::ParameterHandler &prm, const std::string &section) const
    {
      prm.enter_subsection(section);
      const std::string name = prm.get("Model");
      const auto it = entries_.find(name);
      if (it == entries_.end())
        {
          prm.leave_subsection();
          throw InputError("parameter '" + section + "/Model' = '" + name + "': no such law");
        }
      std::unique_ptr<Base> law;
      try
        {
          law = it->second.create(prm);
        }
      catch (...)
        {
          prm.leave_subsection();
          throw;
        }
      prm.leave_subsection();
      return law;
    }

    bool has(const std::string &name) const { return entries_.count(name) > 0; }

  private:
    std::map<std::string, Entry> entries_;
  };
}  // namespace pscreep

// Class: the law's unqualified class name, visible from namespace pscreep.
#define PSCREEP_REGISTER_PLUGIN(Base, Class, name, description)                                      \
  namespace pscreep                                                                                  \
  {                                                                                                  \
    namespace                                                                                        \
    {                                                                                                \
      [[maybe_unused]] const bool registered_##Class =                                               \
        PluginRegistry<Base>::instance().add(name, description, &Class::declare_parameters, &Class::create); \
    }                                                                                                \
  }
