<a><b c/></a>
