<a>a€b</a>
