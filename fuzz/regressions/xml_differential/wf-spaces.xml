<a b="  a  b  "/>
