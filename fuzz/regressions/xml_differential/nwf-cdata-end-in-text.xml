<a>a ]]> b</a>
