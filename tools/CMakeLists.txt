# Programs that write files committed to the repository.
