<a b="&#x10FFFF;"/>
