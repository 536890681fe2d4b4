# Installation and the Debian package. Included from the top level after app/, so the targets
# fragmesh-cli and (when the viewer is built) fragmesh exist. `cmake --build BUILD --target
# package` writes fragmesh_<version>_<arch>.deb into BUILD; packaging/check-deb.sh checks it.
include(GNUInstallDirs)

# The viewer's target belongs to app/gui; its install rule lives here so app/gui stays the
# viewer's. The desktop entry, icons, MIME types and AppStream data are only installed with it:
# without the viewer they would launch nothing.
if(TARGET fragmesh)
  install(TARGETS fragmesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set(res ${PROJECT_SOURCE_DIR}/resources)
  install(FILES ${res}/fragmesh.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${res}/org.fragmesh.FragMesh.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES ${res}/fragmesh-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
    RENAME fragmesh.xml)
  install(FILES ${res}/icons/fragmesh.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  foreach(size 16 22 24 32 48 64 128 256)
    install(FILES ${res}/icons/fragmesh-${size}.png
      DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps RENAME fragmesh.png)
  endforeach()
endif()

# The man page, gzipped as Debian policy wants (-n: no name or timestamp, so builds are reproducible).
set(man_gz ${CMAKE_CURRENT_BINARY_DIR}/fragmesh-cli.1.gz)
add_custom_command(OUTPUT ${man_gz}
  COMMAND gzip -9 -n -c ${CMAKE_CURRENT_SOURCE_DIR}/fragmesh-cli.1 > ${man_gz}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fragmesh-cli.1 VERBATIM)
add_custom_target(fragmesh-man ALL DEPENDS ${man_gz})
install(FILES ${man_gz} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# Debian keeps a package's documents under its package name (GNUInstallDirs would use FragMesh).
set(docdir ${CMAKE_INSTALL_DATADIR}/doc/fragmesh)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${CMAKE_CURRENT_SOURCE_DIR}/copyright
  DESTINATION ${docdir})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${docdir} FILES_MATCHING
  PATTERN "*.md" PATTERN "*.png")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME fragmesh)
set(CPACK_PACKAGE_VENDOR "FragMesh")
set(CPACK_PACKAGE_CONTACT "FragMesh maintainers <fragmesh@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "closed triangle meshes of bone fragments from CT")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)  # RelWithDebInfo binaries are several times larger with their symbols
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "FragMesh maintainers <fragmesh@example.org>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://fragmesh.example.org")
# Depends are computed by dpkg-shlibdeps from the shared libraries the binaries load (ITK, VTK,
# OpenMesh, GDCM, Qt 6); FragMesh's own libraries are static and inside the binaries.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# CPack's DEB generator uses the summary as the Description's first line and formats the text
# below into the extended description (leading spaces, " ." for blank lines).
set(CPACK_PACKAGE_DESCRIPTION "FragMesh turns a CT study of a fractured bone (DICOM folder, NIfTI, NRRD or
MetaImage) into one compact, closed triangle mesh per bone fragment, for
surgical planning, simulation and 3D printing. It follows the tetra-tree
method of Paulano-Godino and Jimenez-Delgado: the mesh vertices are exactly
the CT contour points and there are no triangles inside the bone.

The package holds fragmesh-cli (headless: info, phantom, segment, contours,
mesh, bench; STL, PLY, OBJ and VTP export in LPS or RAS) and, when it was
built, the Qt 6 + VTK viewer fragmesh. The meshes are research output, not a
certified medical device.")
include(CPack)
