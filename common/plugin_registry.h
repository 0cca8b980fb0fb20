// Physics laws as plugins selected by name in an input file (as ASPECT's plugin registries
// or LAMMPS styles). A law registers itself with one line at the end of its .cc file, inside
// its namespace (pscreep::laws),
//   PSCREEP_REGISTER_RATE_LAW(MyLaw, "my law", "one-line description")
// (or PSCREEP_REGISTER_CONTACT_LAW); the class provides
//   struct Parameters : LawParameters { double c = 1.; void add_parameters(prm) override; };
//   static std::unique_ptr<Base> create(const Parameters &parameters);
// (a law without parameters: `using Parameters = LawParameters;`). A section's `Model` entry
// chooses the law (LawChoice). Laws in laws/ are linked whole (CMake), so a new law is one
// .h/.cc pair there and no other file changes.
#pragma once

#include "input_error.h"
#include "parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <map>
#include <memory>
#include <string>

namespace pscreep
{
  /// The parameters of one law, each member bound to an entry of the law's section (see
  /// common/parameters.h); a law without parameters uses this base as it is.
  struct LawParameters
  {
    virtual ~LawParameters() = default;
    virtual void add_parameters(dealii::ParameterHandler &) {}
  };

  template <class Base>
  class PluginRegistry
  {
  public:
    using MakeParameters = std::unique_ptr<LawParameters> (*)();
    using Create = std::unique_ptr<Base> (*)(const LawParameters &);
    struct Entry
    {
      std::string description;
      MakeParameters make_parameters;
      Create create;
    };

    /// The one registry of this kind of law (constructed on first use, so registrations
    /// from static initialisers in any order are safe).
    static PluginRegistry &instance()
    {
      static PluginRegistry registry;
      return registry;
    }

    bool add(const std::string &name, const std::string &description, MakeParameters make_parameters, Create create)
    {
      entries_[name] = Entry{description, make_parameters, create};
      return true;
    }

    const std::map<std::string, Entry> &entries() const { return entries_; }
    bool has(const std::string &name) const { return entries_.count(name) > 0; }

  private:
    std::map<std::string, Entry> entries_;
  };

  /// The law a section chooses (`Model`) and the parameters of every registered law, bound
  /// to the section's entries: the object must outlive the reading of the ParameterHandler.
  template <class Base>
  class LawChoice
  {
  public:
    explicit LawChoice(const std::string &default_model) : model(default_model) {}
    /// A default `automatic` that is no law: it lets code tell "left at the default" from an
    /// explicit choice of any law; create() builds `fallback` for it (doc: what it means).
    LawChoice(const std::string &automatic, const std::string &fallback, const std::string &doc)
        : model(automatic), automatic_(automatic), fallback_(fallback), automatic_doc_(doc)
    {
    }
    /// Whether `Model` is the automatic default.
    bool is_automatic() const { return !automatic_.empty() && model == automatic_; }

    /// Declares `Model` and every law's parameters inside `section` (entered here).
    void add_parameters(dealii::ParameterHandler &prm, const std::string &section)
    {
      section_ = section;
      std::string names = automatic_,
                  doc = automatic_.empty() ? "" : " " + automatic_ + " (default): " + automatic_doc_ + ".";
      for (const auto &[name, e] : PluginRegistry<Base>::instance().entries())
        {
          names += (names.empty() ? "" : "|") + name;
          doc += " " + name + ": " + e.description + ".";
        }
      prm.enter_subsection(section);
      add_parameter(prm, "Model", model, "-", "The law." + doc, dealii::Patterns::Selection(names));
      for (const auto &[name, e] : PluginRegistry<Base>::instance().entries())
        {
          auto &p = parameters_[name] = e.make_parameters();
          p->add_parameters(prm);
        }
      prm.leave_subsection();
    }

    /// The law that `Model` names, built from its parameters.
    std::unique_ptr<Base> create() const
    {
      if (!has(is_automatic() ? fallback_ : model))
        throw InputError("parameter '" + section_ + "/Model' = '" + model + "': no such law");
      return create(is_automatic() ? fallback_ : model);
    }
    /// The registered law `name` (whatever `Model` says), built from its parameters in this
    /// section: a run that compares several laws of one kind.
    std::unique_ptr<Base> create(const std::string &name) const
    {
      const auto it = PluginRegistry<Base>::instance().entries().find(name);
      const auto p = parameters_.find(name);
      if (!has(name)) throw InputError("'" + name + "' is no law of section '" + section_ + "'");
      return it->second.create(*p->second);
    }
    bool has(const std::string &name) const
    {
      return PluginRegistry<Base>::instance().entries().count(name) && parameters_.count(name);
    }

    std::string model;

  private:
    std::string automatic_, fallback_, automatic_doc_;
    std::string section_;
    std::map<std::string, std::unique_ptr<LawParameters>> parameters_;
  };
}  // namespace pscreep

// Used inside the law's namespace (laws: pscreep::laws), where Class is its unqualified name.
#define PSCREEP_REGISTER_PLUGIN(Base, Class, name, description)                                            \
  namespace                                                                                                \
  {                                                                                                        \
    [[maybe_unused]] const bool registered_##Class = ::pscreep::PluginRegistry<Base>::instance().add(      \
      name, description,                                                                                   \
      []() -> std::unique_ptr<::pscreep::LawParameters> { return std::make_unique<Class::Parameters>(); }, \
      [](const ::pscreep::LawParameters &p) -> std::unique_ptr<Base> {                                     \
        return Class::create(static_cast<const Class::Parameters &>(p));                                   \
      });                                                                                                  \
  }
