<a>a > b</a>
