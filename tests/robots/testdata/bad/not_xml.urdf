this is a robot description, honest
link: base
