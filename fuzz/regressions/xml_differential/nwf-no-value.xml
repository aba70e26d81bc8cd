<a><b x/></a>
