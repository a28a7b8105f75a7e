<?xml version="1.0"?>
<!-- Well-formed XML whose root is not <robot>. -->
<html><body><p>not a robot</p></body></html>
