<?xml version="1.0"?>
<robot name="spot"><link name="trunk"/></robot>
