# command-line tool and editor come here
