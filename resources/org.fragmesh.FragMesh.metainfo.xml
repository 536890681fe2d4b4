<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.fragmesh.FragMesh</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>Apache-2.0</project_license>
  <name>FragMesh</name>
  <summary>Closed triangle meshes of bone fragments from CT</summary>
  <description>
    <p>
      FragMesh turns a CT study of a fractured bone into one compact, closed triangle mesh per
      bone fragment, for surgical planning, simulation and 3D printing. The vertices of every
      mesh are exactly the points of the CT slice contours, and there are no triangles inside the
      bone, unlike Marching Cubes.
    </p>
    <p>
      It reads DICOM folders, NIfTI, NRRD and MetaImage volumes and label maps, segments bone and
      separates it into fragments, and meshes each fragment with the tetra-tree method of
      Paulano-Godino and Jiménez-Delgado. Every tuning parameter can be changed live; only the
      stages a change affects are re-run. Meshes are exported as STL, PLY, OBJ or VTP, in the
      LPS or RAS patient frame.
    </p>
    <p>FragMesh is research software, not a certified medical device.</p>
  </description>
  <launchable type="desktop-id">fragmesh.desktop</launchable>
  <icon type="stock">fragmesh</icon>
  <categories>
    <category>Science</category>
    <category>MedicalSoftware</category>
  </categories>
  <keywords>
    <keyword>CT</keyword>
    <keyword>DICOM</keyword>
    <keyword>bone</keyword>
    <keyword>fracture</keyword>
    <keyword>mesh</keyword>
  </keywords>
  <provides>
    <binary>fragmesh</binary>
    <binary>fragmesh-cli</binary>
    <mediatype>application/dicom</mediatype>
    <mediatype>application/x-nifti</mediatype>
    <mediatype>application/x-nrrd</mediatype>
    <mediatype>application/x-metaimage</mediatype>
  </provides>
  <url type="homepage">https://fragmesh.example.org</url>
  <developer_name>FragMesh maintainers</developer_name>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13">
      <description>
        <p>First release: the command line and the viewer.</p>
      </description>
    </release>
  </releases>
</component>
