<a b="&AMP;"/>
