<?xml version="1.0"?>
<!-- One link whose mesh is named through its package's package.xml name
     (tetra_description), not its folder (src/tetra_folder). The URDF lies outside
     the package: the package is found only through a search path. -->
<robot name="tetra">
  <link name="base"><collision><geometry><mesh filename="package://tetra_description/meshes/tetra.stl"/></geometry></collision></link>
</robot>
