# The installed package's components, for find_package(msa [COMPONENTS engine ...]): one per
# exported library of src/ (its EXPORT_NAME: engine, robot, spm, study, ...; `msa` is the whole
# library), each with the external packages its link needs: its own and those of the msa
# libraries it links, transitively, private ones included (a static library's private links are
# its consumers' too). msaConfig.cmake looks up only the requested components' packages, so that
# a consumer of msa::engine alone needs neither NLopt, pagmo2, yaml-cpp, nlohmann_json nor zlib
# (tests/consumer). Derived from the targets' links at configure time, so that it cannot go stale;
# a link to a package not in the table below stops the configuration.
#
# Sets MSA_PACKAGE_COMPONENT_TABLE, the CMake text msaConfig.cmake.in inserts.

# How a consumer finds each external link item: find_dependency's arguments (the package's name
# first).
set(_msa_link_item_packages
    "Eigen3::Eigen=Eigen3 3.4 NO_MODULE"
    "Threads::Threads=Threads"
    "yaml-cpp=yaml-cpp"
    "yaml-cpp::yaml-cpp=yaml-cpp"
    "nlohmann_json::nlohmann_json=nlohmann_json 3"
    "ZLIB::ZLIB=ZLIB"
    "NLopt::nlopt=NLopt"
    "Pagmo::pagmo=pagmo")

# The link item of one INTERFACE_LINK_LIBRARIES entry as an installed consumer sees it: the
# item, or "" for what the install does not carry ($<BUILD_INTERFACE:...>, an empty $<LINK_ONLY:>).
function(_msa_installed_link_item entry out)
  set(item "${entry}")
  # One MATCHES at a time: each evaluation resets CMAKE_MATCH_1, and if() evaluates every operand.
  set(unwrapped TRUE)
  while(unwrapped)
    set(unwrapped FALSE)
    foreach(wrapper LINK_ONLY INSTALL_INTERFACE)
      if(item MATCHES "^\\$<${wrapper}:(.*)>$")
        set(item "${CMAKE_MATCH_1}")
        set(unwrapped TRUE)
      endif()
    endforeach()
  endwhile()
  if(item MATCHES "^\\$<BUILD_INTERFACE:")
    set(item "")
  elseif(item MATCHES "^\\$<")
    message(FATAL_ERROR "cmake/msaPackageComponents.cmake: cannot tell what the installed "
                        "package links for '${entry}' (a generator expression)")
  endif()
  set(${out} "${item}" PARENT_SCOPE)
endfunction()

# The external packages (find_dependency argument strings) that linking `target` needs.
function(_msa_component_packages target out)
  set(packages "")
  set(pending ${target})
  set(seen "")
  while(pending)
    list(POP_FRONT pending current)
    if(current IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${current})
    get_target_property(links ${current} INTERFACE_LINK_LIBRARIES)
    if(NOT links)
      continue()
    endif()
    foreach(entry IN LISTS links)
      _msa_installed_link_item("${entry}" item)
      # Nothing to find: an absolute library path (SuiteSparse's), a plain library name for the
      # linker (-lm), what the install does not carry.
      if(item STREQUAL "" OR IS_ABSOLUTE "${item}"
         OR (NOT TARGET "${item}" AND NOT item MATCHES "::"))
        continue()
      endif()
      if(TARGET ${item})
        get_target_property(imported ${item} IMPORTED)
        if(NOT imported)
          list(APPEND pending ${item})  # one of ours: its own links count too
          continue()
        endif()
      endif()
      set(package "")
      foreach(pair IN LISTS _msa_link_item_packages)
        if(pair MATCHES "^([^=]+)=(.*)$" AND CMAKE_MATCH_1 STREQUAL item)
          set(package "${CMAKE_MATCH_2}")
        endif()
      endforeach()
      if(package STREQUAL "")
        message(FATAL_ERROR "cmake/msaPackageComponents.cmake: ${current} links '${item}', whose "
                            "package a consumer would have to find: add it to "
                            "_msa_link_item_packages")
      endif()
      list(APPEND packages "${package}")
    endforeach()
  endwhile()
  list(REMOVE_DUPLICATES packages)
  set(${out} "${packages}" PARENT_SCOPE)
endfunction()

get_property(_msa_src_targets DIRECTORY ${PROJECT_SOURCE_DIR}/src PROPERTY BUILDSYSTEM_TARGETS)
set(_msa_components "")
set(MSA_PACKAGE_COMPONENT_TABLE "")
foreach(_msa_target IN LISTS _msa_src_targets)
  get_target_property(_msa_type ${_msa_target} TYPE)
  get_target_property(_msa_export_name ${_msa_target} EXPORT_NAME)
  if(NOT _msa_type MATCHES "^(STATIC|SHARED|INTERFACE)_LIBRARY$" OR NOT _msa_export_name)
    continue()
  endif()
  _msa_component_packages(${_msa_target} _msa_packages)
  list(APPEND _msa_components ${_msa_export_name})
  # One find_dependency argument string per package, separated by "|" (the strings hold spaces).
  string(REPLACE ";" "|" _msa_packages "${_msa_packages}")
  string(APPEND MSA_PACKAGE_COMPONENT_TABLE
         "set(_msa_packages_${_msa_export_name} \"${_msa_packages}\")\n")
endforeach()
string(PREPEND MSA_PACKAGE_COMPONENT_TABLE "set(_msa_components ${_msa_components})\n")
