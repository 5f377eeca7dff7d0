<?xml version="1.0"?>
<robot name="meshless">
  <link name="a"><collision><geometry><mesh filename="package://no_such_package/meshes/x.stl"/></geometry></collision></link>
</robot>
