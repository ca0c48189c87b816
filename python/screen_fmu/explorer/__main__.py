from screen_fmu.explorer import main

main()
