<?xml version="1.0"?>
<robot name="mimic"><link name="base"/><link name="a"><collision><geometry><cylinder radius="0.05" length="0.3"/></geometry></collision></link><link name="tip"><collision><origin xyz="0 0 0.1"/><geometry><sphere radius="0.04"/></geometry></collision></link>
<joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
<joint name="j2" type="revolute"><parent link="a"/><child link="tip"/><origin xyz="0 0 0.3" rpy="0 1.5707963 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="j1" multiplier="2"/></joint>
</robot>
