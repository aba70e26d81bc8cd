<a><?xml-stylesheet href="a"?></a>
