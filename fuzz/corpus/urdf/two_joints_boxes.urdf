<?xml version="1.0"?>
<robot name="two"><link name="base"/><link name="a"><collision><origin xyz="0 0 0.15"/><geometry><box size="0.1 0.1 0.3"/></geometry></collision></link><link name="tip"><collision><geometry><cylinder radius="0.03" length="0.2"/></geometry></collision></link>
<joint name="j1" type="continuous"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/></joint>
<joint name="j2" type="revolute"><parent link="a"/><child link="tip"/><origin xyz="0 0 0.3" rpy="0.1 0.2 0.3"/><axis xyz="1 0 0"/><limit lower="-2" upper="2" effort="1" velocity="2"/></joint>
</robot>
