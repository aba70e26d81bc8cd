<a><?pi x</a>
