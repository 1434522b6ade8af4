<?xml version="1.0"?>
<!-- A vehicle alone (no joints): M is its constant spatial inertia diag(40, 40, 40, 1.2, 2.1, 2.5),
     so d1 = 1.2 and d2 = 40 exactly; the certificate must hold them within its round-off margin. -->
<robot name="hull_only">
  <link name="hull"><inertial><mass value="40"/><inertia ixx="1.2" ixy="0" ixz="0" iyy="2.1" iyz="0" izz="2.5"/></inertial></link>
</robot>
