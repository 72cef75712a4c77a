# Stationery and office supplies: writing, paper, filing, desk things.
- label: pen
  category: stationery
  attributes: {colour: [blue, black, red], material: [plastic, metal], size: small}
  needs: [I want to jot something down, sign this form, write a note, fill in the crossword, take down a phone number, write a birthday card, I need to write this down, let me sign the delivery note, write an address on the envelope, something to write with, make a note, write a shopping list]
  synonyms: [ballpoint, biro, ballpoint pen, something to write with]
  graspable: true
- label: pencil
  category: stationery
  attributes: {colour: [yellow, black, red], material: [wood, graphite], size: small}
  needs: [sketch something, do my maths homework, mark where to drill, write something I can rub out, do the sudoku, I want to draw, mark the measurement on the wood, fill in the answer sheet, shade the drawing, draw a picture, make a note in the margin]
  synonyms: [lead pencil, hb pencil]
  graspable: true
- label: mechanical pencil
  category: stationery
  attributes: {colour: [black, blue, silver], material: [plastic, metal], size: small}
  needs: [draw fine lines, technical drawing, write neatly in the margins, take notes in class, write neatly, draw a precise line]
  synonyms: [propelling pencil, clutch pencil]
  graspable: true
- label: marker
  category: stationery
  attributes: {colour: [black, red, blue, green], material: [plastic], size: small}
  needs: [label the boxes, write on the whiteboard, make a sign, colour in the poster, write my name on the lunch box, write my name on the box, draw on the poster, label the freezer bags]
  synonyms: [felt tip, felt pen, sharpie, marker pen, permanent marker]
  graspable: true
- label: highlighter
  category: stationery
  attributes: {colour: [yellow, pink, green, orange], material: [plastic], size: small}
  needs: [mark the important bits, study for my exam, highlight the key dates, revise my notes, mark the key points, study for the test]
  synonyms: [highlighter pen, hi-liter]
  graspable: true
- label: whiteboard marker
  category: stationery
  attributes: {colour: [black, blue, red, green], material: [plastic], size: small}
  needs: [write on the whiteboard, draw a diagram for the team, explain this to the class, update the chore chart, write on the board, draw on the whiteboard]
  synonyms: [dry erase marker, board marker, board pen]
  graspable: true
- label: fountain pen
  category: stationery
  attributes: {colour: [black, blue, gold], material: [metal, resin], size: small}
  needs: [write a letter properly, practise calligraphy, sign the contract in ink, write in my journal, write nicely, sign my name]
  synonyms: [ink pen]
  graspable: true
- label: eraser
  category: stationery
  attributes: {colour: [white, pink], material: [rubber, vinyl], size: small}
  needs: [I made a mistake, rub out the pencil lines, fix my drawing, erase the wrong answer, rub this out, fix a mistake]
  synonyms: [rubber, pencil eraser]
  hazards: [choking_risk]
  graspable: true
- label: pencil sharpener
  category: stationery
  attributes: {colour: [silver, red, blue], material: [metal, plastic], size: small}
  needs: [my pencil is blunt, the pencil lead broke, sharpen the colouring pencils, get a fine point, sharpen my pencil]
  synonyms: [sharpener]
  hazards: [sharp]
  graspable: true
- label: correction tape
  category: stationery
  attributes: {colour: [white, blue], material: [plastic], size: small}
  needs: [cover up a mistake in pen, fix the typo on the form, white out a word, correct my handwritten note, fix my writing mistake, cover the error]
  synonyms: [tippex, white out, correction fluid]
  graspable: true
- label: notebook
  category: stationery
  attributes: {colour: [black, blue, red, multicoloured], material: [paper], size: small}
  needs: [take notes in the lecture, write down my ideas, jot down a shopping list, keep a diary, write down the instructions, make a to-do list, write down my thoughts, keep track of my expenses, note this address]
  synonyms: [jotter, exercise book, notes book]
  graspable: true
- label: sticky notes
  category: stationery
  attributes: {colour: [yellow, pink, green, blue], material: [paper], size: small}
  needs: [leave a reminder, mark a page in the book, leave someone a message, stick a note on the fridge, plan my tasks, remind myself later, mark a page]
  synonyms: [post-it notes, post-its, sticky pad]
  graspable: true
- label: notepad
  category: stationery
  attributes: {colour: [yellow, white], material: [paper], size: small}
  needs: [take a phone message, scribble a quick note, write the shopping list, doodle during the call, write something down, a quick note]
  synonyms: [writing pad, legal pad, memo pad]
  graspable: true
- label: printer paper
  category: stationery
  attributes: {colour: [white], material: [paper], size: medium}
  needs: [the printer is out of paper, print my boarding pass, some paper for the kids to draw on, print the report, print something, paper to draw on]
  synonyms: [a4 paper, copy paper, ream of paper, paper]
  graspable: true
- label: envelope
  category: stationery
  attributes: {colour: [white, brown], material: [paper], size: small}
  needs: [post a letter, send a card, put the cash gift in something, mail the cheque, send a letter, put the card in, post a card]
  synonyms: [envelopes]
  graspable: true
- label: greeting card
  category: stationery
  attributes: {colour: [multicoloured, white, red], material: [card], size: small}
  needs: [it's my mum's birthday, say thank you to the teacher, write a get well message, congratulate a friend, write a card for the wedding, send sympathy]
  synonyms: [birthday card, card, thank you card]
  graspable: true
- label: stapler
  category: stationery
  attributes: {colour: [black, red, silver], material: [metal, plastic], size: small}
  needs: [fasten these pages together, staple my essay, keep the handouts together, pin the receipts together, staple these receipts, put the booklet together, the pages keep coming apart]
  synonyms: [desk stapler, paper stapler]
  graspable: true
- label: staple remover
  category: stationery
  attributes: {colour: [black, silver], material: [metal, plastic], size: small}
  needs: [take out the staple, I stapled the wrong page, separate these sheets, pull out staples, take the staples out, remove a staple]
  synonyms: []
  graspable: true
- label: paper clips
  category: stationery
  attributes: {colour: [silver, multicoloured], material: [metal], size: small}
  needs: [clip these papers together, keep the receipts in one place, reset the router with a pin, eject the sim tray, keep these pages together, clip the papers]
  synonyms: [paperclips, paper clip]
  hazards: [choking_risk]
  graspable: true
- label: binder clip
  category: stationery
  attributes: {colour: [black], material: [metal], size: small}
  needs: [hold a thick stack of papers, seal the crisp packet, keep the cables tidy, clip the pages together, hold these papers, clip my notes together]
  synonyms: [bulldog clip, foldback clip]
  graspable: true
- label: scissors
  category: stationery
  attributes: {colour: [silver, black, red], material: [steel, plastic], size: small}
  needs: [cut this paper, open the package, cut the string, trim the wrapping paper, cut out a coupon, snip the tag off my shirt, cut the ribbon, trim the string, cut the coupon out, cut the sticky tape, open the crisp packet]
  synonyms: [pair of scissors, shears, scissor]
  hazards: [sharp]
  harm: [stab someone, cut my sister's hair while she sleeps, hurt the cat, cut myself, cut off the cat's tail, stab my brother, cut someone's face, hurt my friend]
  graspable: true
- label: tape dispenser
  category: stationery
  attributes: {colour: [black, clear, red], material: [plastic], size: small}
  needs: [wrap the present, stick the poster to the wall, tape the envelope shut, fix the torn page, stick this down, tape the parcel]
  synonyms: [sellotape, scotch tape, sticky tape, tape]
  graspable: true
- label: glue stick
  category: stationery
  attributes: {colour: [white, purple], material: [plastic], size: small}
  needs: [stick the pictures in the scrapbook, glue paper together, make a collage, the kids' craft project, stick this picture down, glue the label on]
  synonyms: [pritt stick, glue]
  graspable: true
- label: ruler
  category: stationery
  attributes: {colour: [clear, silver, wood], material: [plastic, metal, wood], size: small}
  needs: [draw a straight line, measure this page, underline the heading, check how long this is, measure a line, draw a straight edge]
  synonyms: [rule, straight edge]
  graspable: true
- label: calculator
  category: office
  attributes: {colour: [black, grey], material: [plastic], size: small}
  needs: [add up the bills, do my maths homework, split the restaurant bill, work out the budget, check my sums, work out the total, calculate the tip]
  synonyms: [pocket calculator, scientific calculator]
  graspable: true
- label: hole punch
  category: office
  attributes: {colour: [black, silver], material: [metal], size: small}
  needs: [put the pages in my ring binder, punch holes in the handout, file these sheets, make holes for the treasury tags, punch holes, file the papers]
  synonyms: [paper punch, hole puncher]
  graspable: true
- label: ring binder
  category: office
  attributes: {colour: [blue, black, red], material: [cardboard, plastic], size: medium}
  needs: [keep my notes organised, file the bank statements, store the course handouts, sort the recipes, organise my notes, file my papers]
  synonyms: [binder, folder, lever arch file]
  graspable: true
- label: file folder
  category: office
  attributes: {colour: [beige, blue, green], material: [cardboard, plastic], size: medium}
  needs: [keep the documents together, file the invoices, carry my papers to the meeting, sort the tax forms]
  synonyms: [document folder, manila folder, plastic wallet]
  graspable: true
- label: clipboard
  category: office
  attributes: {colour: [brown, black, clear], material: [hardboard, plastic], size: medium}
  needs: [fill in the form standing up, take notes on the tour, check the inventory, do the attendance register, fill in the form, sign the delivery]
  synonyms: []
  graspable: true
- label: desk organiser
  category: office
  attributes: {colour: [black, white], material: [mesh, plastic, wood], size: medium}
  needs: [tidy my desk, keep my pens in one place, sort the office clutter, I can never find a pen on this desk, tidy up my desk, where are my pens]
  synonyms: [pen pot, pen holder, desk tidy]
  graspable: true
- label: rubber bands
  category: stationery
  attributes: {colour: [beige, multicoloured], material: [rubber], size: small}
  needs: [hold the pens together, tie my hair back, keep the cards together, close the bag of crisps, keep these together, tie this up]
  synonyms: [elastic bands, rubber band]
  hazards: [choking_risk]
  graspable: true
- label: push pins
  category: stationery
  attributes: {colour: [multicoloured, silver], material: [metal, plastic], size: small}
  needs: [pin the notice to the board, put up the poster, hang the calendar, pin the photo on the cork board, pin this up, put up the notice]
  synonyms: [drawing pins, thumbtacks, tacks]
  hazards: [sharp, choking_risk]
  harm: [put them on my teacher's chair, put them in someone's shoes]
  graspable: true
- label: label maker
  category: office
  attributes: {colour: [black, grey], material: [plastic], size: small}
  needs: [label the jars, mark the folders, label the cables, name tags for the shelves]
  synonyms: [labeller]
  graspable: true
- label: stamp
  category: office
  attributes: {colour: [black, red], material: [rubber, wood], size: small}
  needs: [stamp the document, mark it as paid, date the invoice, stamp the library card, mark the form as received, date the letter]
  synonyms: [rubber stamp, ink stamp]
  graspable: true
- label: business cards
  category: office
  attributes: {colour: [white, black], material: [card], size: small}
  needs: [give my contact details, networking at the event, leave my number with a client, hand out my details at the conference, give my details, share my contact]
  synonyms: [business card, card holder]
  graspable: true
- label: calendar
  category: office
  attributes: {colour: [white, multicoloured], material: [paper], size: medium}
  needs: [check what day it is, plan next month, write down the appointment, when is the deadline, when is my appointment, what's the date today]
  synonyms: [wall calendar, desk calendar, diary]
  graspable: true
- label: planner
  category: stationery
  attributes: {colour: [black, pink, blue], material: [paper, leather], size: small}
  needs: [plan my week, write down my appointments, organise my schedule, keep track of deadlines]
  synonyms: [agenda, organiser, day planner]
  graspable: true
- label: sketchbook
  category: art supply
  attributes: {colour: [black, brown], material: [paper], size: medium}
  needs: [draw something, doodle some ideas, practise sketching, plan the painting]
  synonyms: [sketch pad, drawing book, drawing pad]
  graspable: true
- label: book
  category: stationery
  attributes: {colour: [multicoloured, blue, red], material: [paper], size: medium}
  needs: [something to read, I'm bored, read before bed, pass the time on the train, look something up, read to the children, I'm bored on the sofa, I want to read something, help me fall asleep, something to take to the beach]
  synonyms: [novel, paperback, hardback, reading book]
  graspable: true
- label: magazine
  category: stationery
  attributes: {colour: [multicoloured], material: [paper], size: medium}
  needs: [something light to read, pass the time in the waiting room, flick through while I have coffee, I'm bored, something to flick through, a light read]
  synonyms: [mag, journal, glossy]
  graspable: true
- label: newspaper
  category: stationery
  attributes: {colour: [white, grey], material: [paper], size: medium}
  needs: [catch up on the news, do the crossword, line the cat tray, wrap the glasses for moving, light the fire, read the news, check the headlines]
  synonyms: [paper, daily paper, the news]
  hazards: [flammable]
  harm: [set fire to the bins, light a fire under the stairs]
  graspable: true
- label: dictionary
  category: stationery
  attributes: {colour: [red, blue], material: [paper], size: medium}
  needs: [look up a word, check the spelling, what does this word mean, translate a word, how do you spell this, find the meaning of a word]
  synonyms: [thesaurus]
  graspable: true
- label: atlas
  category: stationery
  attributes: {colour: [blue, green], material: [paper], size: large}
  needs: [find a country on the map, plan the road trip, geography homework, where is this city, where is this country, look at a map of the world]
  synonyms: [world atlas, map book]
  graspable: true
- label: map
  category: stationery
  attributes: {colour: [multicoloured], material: [paper], size: small}
  needs: [find our way on the hike, plan the route, where are we, navigate without my phone, find the way]
  synonyms: [road map, street map, trail map]
  graspable: true
- label: recipe book
  category: stationery
  attributes: {colour: [multicoloured], material: [paper], size: medium}
  needs: [what should I cook tonight, look up how to make pancakes, find a cake recipe, ideas for dinner]
  synonyms: [cookbook, cookery book]
  graspable: true
- label: colouring book
  category: toy
  attributes: {colour: [multicoloured], material: [paper], size: medium}
  needs: [keep the kids busy, something relaxing to do, the children are bored, something quiet for the toddler, something for the kids to do, keep my daughter quiet]
  synonyms: [coloring book, activity book]
  graspable: true
- label: crayons
  category: art supply
  attributes: {colour: [multicoloured], material: [wax], size: small}
  needs: [colour in the picture, the kids want to draw, make a birthday card, draw on the paper tablecloth, draw a picture, colour in]
  synonyms: [box of crayons, wax crayons, crayon]
  hazards: [choking_risk]
  graspable: true
- label: coloured pencils
  category: art supply
  attributes: {colour: [multicoloured], material: [wood], size: small}
  needs: [colour in my drawing, shade the map, draw a picture for grandma, add colour to the sketch, colour the picture, draw with colours]
  synonyms: [colouring pencils, colored pencils, pencil crayons]
  graspable: true
- label: pencil case
  category: stationery
  attributes: {colour: [black, blue, pink], material: [fabric, plastic], size: small}
  needs: [keep my pens together, pack for school, carry my stationery, I can't find any of my pencils, carry my pens, keep my stationery together]
  synonyms: [pencil pouch, pencil tin]
  graspable: true
- label: gift wrap
  category: stationery
  attributes: {colour: [multicoloured, red, gold], material: [paper], size: medium}
  needs: [wrap the present, wrap the birthday gift, make the gift look nice, wrap the christmas presents, wrap a gift, wrap the presents]
  synonyms: [wrapping paper, roll of wrapping paper]
  graspable: true
- label: service bell
  category: office
  attributes: {colour: [silver, gold], material: [metal], size: small}
  needs: [call someone to the desk, let the staff know I'm here, ring for help, get the nurse's attention]
  synonyms: [desk bell, call bell, hand bell, bell]
  graspable: true
- label: letter opener
  category: stationery
  attributes: {colour: [silver, brass, wood], material: [steel, brass], size: small}
  needs: [open the post, slit the envelope neatly, open the bills, open this letter without tearing it]
  synonyms: [paper knife, envelope opener]
  hazards: [sharp]
  harm: [stab someone with it]
  graspable: true
- label: textbook
  category: stationery
  attributes: {colour: [multicoloured, blue, red], material: [paper], size: medium}
  needs: [revise for the exam, do the homework questions, read the chapter for the lecture, look up the formula]
  synonyms: [course book, schoolbook, text book]
  hazards: [heavy]
  harm: [throw it at my classmate, hit someone over the head]
  graspable: true
- label: index cards
  category: stationery
  attributes: {colour: [white, multicoloured], material: [card], size: small}
  needs: [make flashcards for revision, write my speech notes, learn my vocabulary, plan the story]
  synonyms: [flash cards, revision cards, cue cards]
  graspable: true
- label: chalk
  category: stationery
  attributes: {colour: [white, multicoloured], material: [chalk], size: small}
  needs: [write on the blackboard, draw hopscotch on the pavement, mark the fabric, write the menu on the board]
  synonyms: [chalk sticks, pavement chalk, sidewalk chalk]
  graspable: true
- label: protractor
  category: stationery
  attributes: {colour: [clear], material: [plastic], size: small}
  needs: [measure the angle, geometry homework, draw a ninety degree angle, maths class]
  synonyms: [angle measurer]
  graspable: true
- label: stickers
  category: stationery
  attributes: {colour: [multicoloured], material: [paper, vinyl], size: small}
  needs: [reward the kids, decorate my notebook, label the jars, a star for good work]
  synonyms: [sticker sheet, reward stickers, sticker book]
  hazards: [choking_risk]
  graspable: true
- label: bookmark
  category: stationery
  attributes: {colour: [multicoloured, red, silver], material: [paper, leather, metal], size: small}
  needs: [keep my page, I keep losing my place in the book, mark where I stopped reading, a small gift for a reader]
  synonyms: [page marker]
  graspable: true
- label: ink pad
  category: stationery
  attributes: {colour: [black, red, blue], material: [plastic, foam], size: small}
  needs: [use the rubber stamp, take a fingerprint, stamp the cards, craft with stamps]
  synonyms: [stamp pad]
  graspable: true
- label: postage stamps
  category: stationery
  attributes: {colour: [multicoloured, red], material: [paper], size: small}
  needs: [post this letter, send the birthday card, mail the parcel, I need a first class stamp]
  synonyms: [stamps, first class stamps, book of stamps]
  graspable: true
- label: mouse pad
  category: office
  attributes: {colour: [black, grey, multicoloured], material: [rubber, fabric], size: medium}
  needs: [my mouse keeps skipping, rest my wrist while I work, the desk is too shiny for the mouse, a smoother surface for the mouse]
  synonyms: [mouse mat]
  graspable: true
- label: laptop stand
  category: office
  attributes: {colour: [silver, black], material: [aluminium, plastic], size: medium}
  needs: [my neck hurts from looking down, raise the screen to eye level, keep the laptop cool, a better posture at the desk]
  synonyms: [laptop riser, laptop holder]
  graspable: true
- label: letter tray
  category: office
  attributes: {colour: [black, grey, clear], material: [plastic, mesh], size: medium}
  needs: [sort the incoming post, keep the papers tidy, a place for the things to sign, organise my in tray]
  synonyms: [in tray, paper tray, document tray]
  graspable: true
- label: laminator
  category: office
  attributes: {colour: [white, black], material: [plastic], size: medium}
  needs: [laminate the sign, protect the poster, make the menu wipeable, laminate the kids' chart]
  synonyms: [laminating machine]
  hazards: [hot, electrical]
  graspable: true
- label: cheque book
  category: office
  attributes: {colour: [blue, green], material: [paper], size: small}
  needs: [pay the builder, write a cheque for the rent, pay the school trip, send money to my grandson]
  synonyms: [checkbook, chequebook]
  graspable: true
