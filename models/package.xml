<?xml version="1.0"?>
<package format="2">
  <name>tooluse</name>
  <version>0.1.0</version>
  <description>Models of the tool-use scene: Baxter (built from Rethink's published kinematic facts),
    the table, the tube, the cube and the tool sets; the scenario files.</description>
  <maintainer email="tooluse@localhost">tooluse</maintainer>
  <license>BSD-3-Clause</license>
</package>
