// The names the scene file uses for each enumeration, shared by the reader and the printer.
#pragma once

#include <array>
#include <string_view>
#include <utility>

#include "scene/scene_spec.h"

namespace shearbox::scene {

template <typename Enum, std::size_t N>
using NameTable = std::array<std::pair<std::string_view, Enum>, N>;

inline constexpr NameTable<SizeDistributionKind, 2> kDistributionNames{
    {{"uniform", SizeDistributionKind::uniform}, {"constant", SizeDistributionKind::constant}}};
inline constexpr NameTable<ProtocolType, 2> kProtocolNames{
    {{"free", ProtocolType::free}, {"direct_shear", ProtocolType::direct_shear}}};
inline constexpr NameTable<PackingMethod, 2> kPackingNames{
    {{"growth", PackingMethod::growth}, {"pour", PackingMethod::pour}}};
inline constexpr NameTable<NormalControl, 3> kNormalControlNames{
    {{"constant_load", NormalControl::constant_load},
     {"constant_volume", NormalControl::constant_volume},
     {"constant_stiffness", NormalControl::constant_stiffness}}};
inline constexpr NameTable<ContactLaw, 2> kContactLawNames{
    {{"hertz_mindlin", ContactLaw::hertz_mindlin}, {"linear", ContactLaw::linear}}};
inline constexpr NameTable<RotationScheme, 2> kRotationSchemeNames{
    {{"splitting", RotationScheme::splitting}, {"paper_euler", RotationScheme::paper_euler}}};
inline constexpr NameTable<BulletContact, 2> kBulletContactNames{
    {{"rigid", BulletContact::rigid}, {"soft", BulletContact::soft}}};
inline constexpr NameTable<MassPropertiesMethod, 2> kMassPropertiesNames{
    {{"voxel", MassPropertiesMethod::voxel}, {"exact", MassPropertiesMethod::exact}}};

// The file name of an enumerator (every enumerator is in its table).
template <typename Enum, std::size_t N>
constexpr std::string_view name_of(const NameTable<Enum, N>& table, Enum value) {
  for (const auto& [name, entry] : table)
    if (entry == value) return name;
  return {};
}

// The template name that means "a single sphere" in particles; no clump template may use it.
inline constexpr std::string_view kSphereTemplate = "sphere";

}  // namespace shearbox::scene
