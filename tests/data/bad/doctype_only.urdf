<?xml version="1.0"?>
<!DOCTYPE robot>
<robot name="r"><link name="base"/></robot>
