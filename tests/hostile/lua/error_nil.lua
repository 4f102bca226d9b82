-- error(nil): the message must still say something.
error(nil)
